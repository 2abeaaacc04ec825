#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default robot setup.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
# The same configuration as scripts/run-tests.sh, so either command reuses the other's build.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DMANIP_WERROR=ON >/dev/null
cmake --build build -j "$(nproc)"
# One simulated game of tic-tac-toe with the default setup; extra arguments go to the game
# (for example --games 10 --blue perfect, or --record game.json for apps/viewer).
./build/bin/tictactoe --config config/handeye_sim.yaml "$@"
