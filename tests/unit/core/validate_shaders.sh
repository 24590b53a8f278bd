#!/usr/bin/env bash
# Assembles every shader variant and validates each stage with glslangValidator (OpenGL GLSL
# semantics). Usage: validate_shaders.sh DUMPER OUTDIR
set -euo pipefail
dumper=$1 out=$2
command -v glslangValidator >/dev/null || { echo "FAILED: glslangValidator missing (Debian package glslang-tools)"; exit 1; }
rm -rf "$out"
"$dumper" "$out"
failed=0 count=0
for f in "$out"/*; do
  count=$((count + 1))
  if ! log=$(glslangValidator "$f" 2>&1); then
    echo "FAILED: $f"; echo "$log"; failed=$((failed + 1))
  fi
done
echo "$count stage files validated, $failed failed"
[ "$failed" -eq 0 ]
