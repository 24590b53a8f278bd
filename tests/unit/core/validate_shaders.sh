#!/usr/bin/env bash
# Assembles the stages of every shader variant the renderer can build (fdphong_shader_variants,
# from the program cache's own description) and validates each with glslangValidator (OpenGL GLSL
# semantics), one per core. Usage: validate_shaders.sh DUMPER OUTDIR
set -euo pipefail
dumper=$1 out=$2
command -v glslangValidator >/dev/null || { echo "FAILED: glslangValidator missing (Debian package glslang-tools)"; exit 1; }
rm -rf "$out"
"$dumper" "$out"
validate() {
  if ! log=$(glslangValidator "$1" 2>&1); then
    printf 'FAILED: %s\n%s\n' "$1" "$log"
  fi
}
export -f validate
count=$(find "$out" -type f ! -name variants.txt | wc -l)
[ "$count" -gt 0 ] || { echo "FAILED: no stage files written"; exit 1; }
report=$(find "$out" -type f ! -name variants.txt -print0 | xargs -0 -n 1 -P "$(nproc)" bash -c 'validate "$0"')
failed=$(printf '%s' "$report" | grep -c '^FAILED: ' || true)
[ -z "$report" ] || printf '%s\n' "$report"
echo "$count stage files validated, $failed failed"
[ "$failed" -eq 0 ]
