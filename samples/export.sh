#!/usr/bin/env bash
# Deploying the pipeline's best net: exports the net that samples/paper.sh
# shows (OUT_DIR/shown.net, the best walking paper run's) as C and as ONNX, compiles a tiny
# standalone C program around the C (samples/export/replay.c) and replays the
# generalisation set through it, checking it against elman-test bit for bit;
# with ONNX Runtime installed by the build (BUILD_DIR/onnxruntime), the ONNX
# model is replayed too (within 1e-6).
#
#   samples/export.sh [BUILD_DIR [OUT_DIR]]
#
# OUT_DIR (default out) is the folder paper.sh wrote; the results go into
# OUT_DIR/export: gait.h, gait.c, gait.onnx, replay, outputs_c.tsv.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build} out=${2:-out}
[ "${1:-}" = -h ] || [ "${1:-}" = --help ] && { sed -n '2,12p' "$0"; exit 0; }
tools=$(cd "$build/tools" && pwd)
net=$out/shown.net
[ -f "$net" ] || { echo "export.sh: $net is missing: run samples/paper.sh first" >&2; exit 1; }
cc=${CC:-cc}
dest=$out/export
mkdir -p "$dest"
echo "export.sh: exporting $net" >&2
"$tools/elman-export" --net "$net" --format c --name gait -o "$dest"
"$tools/elman-export" --net "$net" --format onnx --name gait -o "$dest"

$cc -std=c99 -O2 -ffp-contract=off -Wall -Wextra -pedantic -Werror -I"$dest" "$here/export/replay.c" "$dest/gait.c" \
  -o "$dest/replay" -lm
# The generalisation set's inputs, one row per pattern (SNNS wraps them over lines).
awk '/^# Input pattern/ { row = ""; inside = 1; next }
  /^# / { if (inside) print row; inside = 0; next }
  inside { row = row $0 }
  END { if (inside) print row }' "$out/gen.pat" > "$dest/gen_inputs.tsv"
"$dest/replay" < "$dest/gen_inputs.tsv" > "$dest/outputs_c.tsv"
"$tools/elman-test" --net "$net" --patterns "$out/gen.pat" --outputs "$dest/outputs_ours.tsv" > /dev/null
if cmp -s "$dest/outputs_c.tsv" "$dest/outputs_ours.tsv"; then
  echo "export.sh: C: $(wc -l < "$dest/outputs_c.tsv") steps, bit-identical to elman-test"
else
  echo "export.sh: C: the outputs differ from elman-test" >&2
  exit 1
fi

ort=$(cd "$build" && pwd)/onnxruntime/node_modules
if [ -d "$ort/onnxruntime-node" ] && command -v node > /dev/null; then
  # The first state: the model's metadata entry initial_state, which is
  # also what gait_reset sets.
  sed -n 's/^  s->context\[[0-9]*\] = \([^f]*\)f;.*/\1/p' "$dest/gait.c" | paste -sd' ' > "$dest/initial_state.txt"
  NODE_PATH=$ort node "$here/export/ort_replay.js" "$dest/gait.onnx" "$dest/gen_inputs.tsv" \
    "$dest/outputs_ours.tsv" 1e-6 "$dest/initial_state.txt" 2> /dev/null | sed 's/^ort_replay/export.sh: ONNX Runtime/'
else
  echo "export.sh: ONNX Runtime not installed under $build/onnxruntime: ONNX replay skipped" >&2
fi
size() { echo "$(wc -l < "$1") lines, $(wc -c < "$1") bytes"; }
echo "export.sh: sizes: $(size "$dest/gait.c") gait.c, $(size "$dest/gait.h") gait.h, $(wc -c < "$dest/gait.onnx") bytes gait.onnx"
