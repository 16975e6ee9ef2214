#!/usr/bin/env bash
# Installs rrsim's build and test dependencies (Debian 12 packages) when missing.
# Idempotent: packages already present are left alone; runs apt-get only when needed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  libassimp-dev libopencv-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  liburdfdom-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liborocos-kdl-dev libompl-dev
  assimp-testmodels
  clang libclang-rt-14-dev
  python3 python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
