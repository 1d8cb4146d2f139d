#!/usr/bin/env bash
# Deploying the pipeline's best net: exports the net that samples/paper.sh
# shows (the best walking paper run) as C and as ONNX, compiles a tiny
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
[ -f "$out/table5.tsv" ] || { echo "export.sh: $out/table5.tsv is missing: run samples/paper.sh first" >&2; exit 1; }
cc=${CC:-cc}

# The same choice as paper.sh's figures: the paper run whose selected net
# walks farthest, else the first seed's.
best_run=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["kind"] == "paper" && $c["selected_walks"] == 1 && (best == "" || $c["selected_distance_m"] > d) {
    best = $c["kind"] "-" $c["seed"]; d = $c["selected_distance_m"] }
  END { print best }' "$out/table5.tsv")
[ -n "$best_run" ] || best_run=$(basename "$(ls -d "$out"/runs/paper-* | head -1)")
net=$out/runs/$best_run/best.net
[ -f "$out/runs/$best_run/selected.net" ] && net=$out/runs/$best_run/selected.net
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
  NODE_PATH=$ort node "$here/../tests/export/ort_replay.js" "$dest/gait.onnx" "$dest/gen_inputs.tsv" \
    "$dest/outputs_ours.tsv" 1e-6 "$dest/initial_state.txt" 2> /dev/null | sed 's/^ort_replay/export.sh: ONNX Runtime/'
else
  echo "export.sh: ONNX Runtime not installed under $build/onnxruntime: ONNX replay skipped" >&2
fi
echo "export.sh: sizes: $(wc -lc < "$dest/gait.c" | awk '{print $1 " lines, " $2 " bytes"}') gait.c," \
  "$(wc -lc < "$dest/gait.h" | awk '{print $1 " lines, " $2 " bytes"}') gait.h, $(wc -c < "$dest/gait.onnx") bytes gait.onnx"
