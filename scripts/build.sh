#!/usr/bin/env bash
# Installs what is missing, then configures and builds rrsim (Release) into ./build.
set -euo pipefail
cd "$(dirname "$0")/.."
# Ninja for a new build tree (a tree configured before keeps its generator): it compiles a target's
# files while the libraries it links are still being built, which make does not.
export CMAKE_GENERATOR=${CMAKE_GENERATOR:-Ninja}
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
