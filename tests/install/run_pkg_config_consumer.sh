#!/usr/bin/env bash
# Installs fdphong from BUILD, moves the prefix elsewhere (the .pc files must be relocatable),
# checks every installed .pc (pkg-config --validate, no build or source path in it) and builds
# tests/install/pkg_config/host.cpp with plain `c++ $(pkg-config --cflags --libs ...)`, no CMake,
# then runs it. Usage: run_pkg_config_consumer.sh SOURCE BUILD SCRATCH
set -euo pipefail
source=$1 build=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/staging" >/dev/null
mv "$scratch/staging" "$scratch/prefix"
pcdir=$(dirname "$(find "$scratch/prefix" -name fdphong.pc -print -quit)")
[[ -f $pcdir/fdphong.pc ]] || { echo "no fdphong.pc installed under $scratch/prefix" >&2; exit 1; }
export PKG_CONFIG_PATH=$pcdir
for pc in "$pcdir"/fdphong*.pc; do
  pkg-config --validate "$pc"
  if grep -F -e "$build" -e "$source" -e "$scratch/staging" "$pc"; then
    echo "$pc names a build, source or install-time path" >&2
    exit 1
  fi
  echo "$(basename "$pc"): $(pkg-config --libs "$(basename "$pc" .pc)")"
done
modules="fdphong fdphong-io fdphong-headless"
# shellcheck disable=SC2046  # the flags are meant to split into words
c++ -std=c++17 -o "$scratch/host" "$source/tests/install/pkg_config/host.cpp" $(pkg-config --cflags --libs $modules)
"$scratch/host" "$scratch/render.png"
