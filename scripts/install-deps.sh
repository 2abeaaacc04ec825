#!/usr/bin/env bash
# Installs the Debian packages the project builds against, only when something is missing.
set -euo pipefail
packages=(
  libompl-dev libbullet-dev liburdfdom-dev liburdfdom-headers-dev liburdfdom-tools
  libassimp-dev libeigen3-dev libboost-dev libboost-filesystem-dev
  libboost-program-options-dev libboost-system-dev libboost-serialization-dev
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev cmake g++ ninja-build pkg-config
  libtinyxml-dev libconsole-bridge-dev nlohmann-json3-dev chromium ompl-demos ccache parallel
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libopencv-calib3d-dev libelf-dev clang libclang-rt-14-dev
  liborocos-kdl-dev libfcl-dev libjs-three
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
