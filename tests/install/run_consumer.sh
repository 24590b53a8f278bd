#!/usr/bin/env bash
# Installs fdphong from BUILD into a scratch prefix, extracts the CMake and C++ blocks of
# docs/embedding.md into an outside project, builds it against the installed package with
# find_package(fdphong CONFIG) and runs it; then builds and runs tests/install/bindings (a host
# that keeps its own buffers at binding 0) the same way. Usage: run_consumer.sh SOURCE BUILD SCRATCH
set -euo pipefail
source=$1 build=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch/app"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
python3 - "$source/docs/embedding.md" "$scratch/app" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
# The example is the one cmake block and the cpp block right after it; other cpp blocks in the
# page are fragments (a FrameBudget loop, ...) and are not built.
cmake = re.findall(r"```cmake\n(.*?)```", text, re.S)
assert len(cmake) == 1, "docs/embedding.md must hold exactly one cmake block (the example's)"
cpp = re.findall(r"```cpp\n(.*?)```", text[text.index("```cmake\n"):], re.S)
assert cpp, "docs/embedding.md must hold the example's cpp block after its cmake block"
lines = cpp[0].count("\n")
assert lines < 60, f"the embedding example has {lines} lines; the docs promise under 60"
open(sys.argv[2] + "/CMakeLists.txt", "w").write(cmake[0])
open(sys.argv[2] + "/host.cpp", "w").write(cpp[0])
print(f"example: {lines} lines of C++")
PY
# The package must not look for the loaders' parsers (they are compiled into fdphong::io): with
# them made unfindable, find_package(fdphong) still succeeds.
cmake -S "$scratch/app" -B "$scratch/app/build" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=ON -DCMAKE_DISABLE_FIND_PACKAGE_tinyobjloader=ON >/dev/null
cmake --build "$scratch/app/build" >/dev/null
"$scratch/app/build/host"
# A host with its own buffers at binding 0 that gives fdphong other binding points.
cmake -S "$source/tests/install/bindings" -B "$scratch/bindings" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/bindings" >/dev/null
"$scratch/bindings/bindings_host"
