#!/usr/bin/env bash
# Installs, from Debian's packages, whatever isomesh needs that the machine lacks.
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config
  libopenmesh-dev libvtk9-dev libopenvdb-dev libcgal-dev libglm-dev libtbb-dev
  libboost-iostreams-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  libgtest-dev libbenchmark-dev xvfb
  gnuplot-nox
  # scripts/fuzz.sh: clang with libFuzzer and the sanitizer runtimes (only
  # recommended by clang, so not installed where recommends are off).
  clang libclang-rt-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
else
  echo "setup: all packages present"
fi
