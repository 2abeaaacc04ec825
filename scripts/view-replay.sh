#!/bin/sh
# Opens the replay viewer (apps/viewer/index.html) on a replay, from disk, with no server:
#
#   scripts/view-replay.sh [--print] REPLAY.json [QUERY]
#
# A page opened from disk cannot read a JSON file by itself, so this writes REPLAY.json.js
# beside the replay (or, when that folder cannot be written, in a temporary folder): the same
# JSON as `window.REPLAY_DATA = ...;`, which the page loads with ?script=. QUERY is added to
# the page's address, e.g. "view=3d&time=end". The page's 3D view loads three.js from Debian's
# libjs-three under /usr/share/javascript/three (apt install libjs-three). --print prints the
# address instead of opening it with $BROWSER or xdg-open.
set -eu

print=false
if [ "${1:-}" = "--print" ]; then
  print=true
  shift
fi
if [ $# -lt 1 ] || [ $# -gt 2 ] || [ ! -f "$1" ]; then
  echo "usage: $0 [--print] REPLAY.json [QUERY]" >&2
  exit 2
fi
replay=$(realpath "$1")
query=${2:-}
viewer=$(realpath "$(dirname "$0")/../apps/viewer/index.html")

script="$replay.js"
if ! touch "$script" 2>/dev/null; then
  script="$(mktemp -d)/$(basename "$replay").js"
fi
{
  printf 'window.REPLAY_DATA = '
  cat "$replay"
  printf ';\n'
} >"$script"

# The paths as parts of an address: the characters that would end or split them, escaped.
escape() { printf '%s' "$1" | sed 's/%/%25/g; s/ /%20/g; s/#/%23/g; s/&/%26/g; s/?/%3F/g'; }
url="file://$(escape "$viewer")?script=file://$(escape "$script")${query:+&$query}"
if $print; then
  echo "$url"
elif [ -n "${BROWSER:-}" ]; then
  "$BROWSER" "$url"
elif command -v xdg-open >/dev/null; then
  xdg-open "$url"
else
  echo "open in a browser: $url"
fi
