#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default robot setup.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
./build/bin/manip plugins
./build/bin/manip check-config config/handeye_sim.yaml
