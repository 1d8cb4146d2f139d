#!/usr/bin/env bash
# The paper's experiment end to end on our simulation, with pictures:
# teacher patterns, five Elman nets trained with JE_Rprop (Table 4/5),
# the learning curve (Figure 6), filmstrips of the half-ellipse and the
# neural gait (Figures 7, 8), joint angles and footfalls, walk-based model
# selection, the robustness table and report.md tying it together.
#
#   samples/paper.sh [BUILD_DIR [OUT_DIR]] [--reduced] [--full-robustness]
#
# BUILD_DIR (default build) holds the built tools in BUILD_DIR/tools; OUT_DIR
# (default out) receives everything. Re-runnable: OUT_DIR is rebuilt.
# --reduced: a small, fast version of every step (for CI).
# --full-robustness: at least 20 trials of 120 s per column instead of 5 of 40 s.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=build out=out reduced=0 full=0
positional=()
for a in "$@"; do
  case $a in
    --reduced) reduced=1 ;;
    --full-robustness) full=1 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "paper.sh: unknown option $a" >&2; exit 1 ;;
    *) positional+=("$a") ;;
  esac
done
[ ${#positional[@]} -ge 1 ] && build=${positional[0]}
[ ${#positional[@]} -ge 2 ] && out=${positional[1]}
tools=$(cd "$build/tools" && pwd)
for t in ode-teacher elman-net elman-train elman-test ode-runner survival-table tsv-select sweep-merge; do
  [ -x "$tools/$t" ] || { echo "paper.sh: $tools/$t is missing: build first" >&2; exit 1; }
done
command -v gnuplot > /dev/null || { echo "paper.sh: gnuplot is missing (Debian package gnuplot-nox)" >&2; exit 1; }

# The paper's protocol (Section 5, Table 4) and our defaults.
patterns=6000 split=3000 cycles=1000 test_interval=10 save_every=100 seeds="1 2 3 4 5"
walk=300 checkpoint_walk=30 robust_trials=5 robust_walk=40 robust_quick=--quick
input_noise=2
if [ "$full" = 1 ]; then robust_trials=20 robust_walk=120 robust_quick=""; fi
if [ "$reduced" = 1 ]; then
  patterns=480 split=240 cycles=40 test_interval=10 save_every=20 seeds="1 2"
  walk=12 checkpoint_walk=8 robust_trials=2 robust_walk=8 robust_quick=--quick
fi
learn_params="0.001 0.01 5 0"                # JE_Rprop: delta0, delta_max, weight decay 10^-5, teacher forcing
init_params="0.0001 -0.0001 0 1 0.2"         # JE_Weights: forward weights in [-1e-4, 1e-4], context 0.2
jobs=2

rm -rf "$out"
mkdir -p "$out/runs" "$out/figures"
out=$(cd "$out" && pwd)
log() { printf '[%s] %s\n' "$(date +%H:%M:%S)" "$*" >&2; }
# Each table is written whole or not at all: into a temporary file, then renamed.
into() { cat > "$1.tmp" && mv "$1.tmp" "$1"; }
# An interrupted run leaves no temporary file, says what it left, and ends by
# the signal, so that a calling script stops too.
interrupted() {
  find "$out" -name '*.tmp*' -type f -delete 2> /dev/null
  echo "paper.sh: interrupted; $out is incomplete (a new run rebuilds it)" >&2
  trap - "$1"
  kill -s "$1" $$
}
trap 'interrupted INT' INT
trap 'interrupted TERM' TERM
export SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-$(date +%s)}

log "1. teacher: $patterns patterns ($split learning, the rest generalisation)"
"$tools/ode-teacher" --patterns "$patterns" --split "$split" -o "$out/learn.pat" --test "$out/gen.pat" \
  --summary "$out/teacher.tsv" --settings "$out/teacher_settings.tsv" --baselines "$out/baselines.tsv" \
  2> "$out/teacher.log"
"$tools/ode-teacher" --patterns "$split" --input-noise "$input_noise" -o "$out/learn_noise.pat" 2> "$out/teacher_noise.log"

log "2. the untrained net: Elman 16-10-12, TanH hidden, IdentityPlusBias outputs"
"$tools/elman-net" --inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH \
  --output-act Act_IdentityPlusBias --name paper -o "$out/paper.net"

log "3. training: JE_Rprop $learn_params, $cycles cycles, seeds $seeds, with and without input noise"
for kind in paper noise; do
  for s in $seeds; do echo "$kind $s"; done
done | xargs -P "$jobs" -n 2 sh -c '
  kind=$1 seed=$2 dir="'"$out"'/runs/$kind-$seed"
  pat="'"$out"'/learn.pat"; [ "$kind" = noise ] && pat="'"$out"'/learn_noise.pat"
  mkdir -p "$dir"
  "'"$tools"'/elman-train" --net "'"$out"'/paper.net" --patterns "$pat" --test "'"$out"'/gen.pat" \
    --test-interval '"$test_interval"' --keep best --learn-func JE_Rprop --learn-params '"$learn_params"' \
    --init-func JE_Weights --init-params '"$init_params"' --seed "$seed" --cycles '"$cycles"' \
    --save-every '"$save_every"' --save-pattern "$dir/ckpt_%04d.net" -o "$dir/best.net" --log "$dir/log.tsv" --quiet
' sh

export PATH=$tools:$PATH  # tsv-select for the scripts in lib/
log "4. walk-based selection over the checkpoints ($checkpoint_walk s walks) and the final walks ($walk s)"
for dir in "$out"/runs/*; do
  # No selected checkpoint when every one fell: the best epoch's net stands in.
  "$tools/ode-runner" "$dir"/ckpt_*.net --duration "$checkpoint_walk" --context-init 0.2 \
    --selection "$dir/selection.tsv" --summary "$dir/checkpoints.tsv" --best "$dir/selected.net" --if-none skip \
    2> "$dir/checkpoints.log"
done
# The walk-selected checkpoint walks again only where it is not the best epoch's net.
final_nets=()
for dir in "$out"/runs/*; do
  final_nets+=("$dir/best.net")
  [ -f "$dir/selected.net" ] && ! cmp -s "$dir/selected.net" "$dir/best.net" && final_nets+=("$dir/selected.net")
done
"$tools/ode-runner" "${final_nets[@]}" --duration "$walk" --context-init 0.2 --summary "$out/final_walks.tsv" \
  2> "$out/final_walks.log"

log "5. Table 5"
# The best epoch of a training log: the tested cycle with the lowest
# generalisation SSE (the earliest of equals), its generalisation MSE, and the
# learning MSE of its weights: the trainNet error of the next cycle (computed
# before that cycle's update), or for the last cycle its own.
run_errors() {  # LOG -> best_epoch mse_learn mse_gen
  local best gen learn
  IFS=$'\t' read -r best gen < <(tsv-select "$1" --min test_SSE --columns cycle,test_MSE --no-header)
  learn=$(tsv-select "$1" --where cycle=$((best + 1)) --columns MSE --no-header)
  [ -n "$learn" ] || learn=$(tsv-select "$1" --where cycle="$best" --columns MSE --no-header)
  printf '%s\t%s\t%s' "$best" "$learn" "$gen"
}
walk_of() {  # NET -> walks distance_m of its final walk, NA NA without one
  local walk
  walk=$(tsv-select "$out/final_walks.tsv" --where controller="$1" --columns walks,distance_m --no-header)
  printf '%s' "${walk:-NA	NA}"
}
{
  printf 'kind\tseed\tbest_epoch\tmse_learn\tmse_gen\tbest_walks\tbest_distance_m\tselected\tselected_walks\tselected_distance_m\n'
  for dir in "$out"/runs/*; do
    name=$(basename "$dir") kind=${name%-*} seed=${name#*-}
    errors=$(run_errors "$dir/log.tsv")
    # The selected checkpoint's cycle, from its name ckpt_NNNN.net.
    selected=$(tsv-select "$dir/selection.tsv" --where selected=1 --columns controller --no-header |
               sed -n 's/.*ckpt_0*\([0-9][0-9]*\)\.net$/\1/p')
    [ -n "$selected" ] || selected=NA
    selected_net=$dir/selected.net
    cmp -s "$selected_net" "$dir/best.net" && selected_net=$dir/best.net
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$kind" "$seed" "$errors" "$(walk_of "$dir/best.net")" "$selected" \
      "$(walk_of "$selected_net")"
  done
} | into "$out/table5.tsv"
"$here/lib/table5.sh" "$out" | into "$out/table5.md"

walker() { if [ -f "$1/selected.net" ]; then echo "$1/selected.net"; else echo "$1/best.net"; fi; }

log "6. figures"
# The net shown: the paper run's net that walks farthest in the final walk
# (ode-runner --best-by walks over the same walks again), else the first seed's.
paper_walkers=()
for dir in "$out"/runs/paper-*; do paper_walkers+=("$(walker "$dir")"); done
"$tools/ode-runner" "${paper_walkers[@]}" --duration "$walk" --context-init 0.2 --best-by walks \
  --best "$out/shown.net" --best-name "$out/shown.txt" --if-none skip 2> "$out/shown.log"
if [ -f "$out/shown.txt" ]; then
  best_run=$(basename "$(dirname "$(cat "$out/shown.txt")")")
else
  best_run=paper-$(echo $seeds | cut -d' ' -f1)
  cp "$(walker "$out/runs/$best_run")" "$out/shown.net"
fi
shown_net=$out/shown.net
film=0; [ "$walk" -lt 24 ] || film=12   # a cycle once the gait has settled
"$tools/ode-runner" --controller ellipse --duration "$walk" --record "$out/teacher_walk.tsv" \
  --filmstrip "$out/figures/teacher_film.dat" --film-from "$film" 2> /dev/null
"$tools/ode-runner" "$shown_net" --duration "$walk" --context-init 0.2 --record "$out/net_walk.tsv" \
  --filmstrip "$out/figures/net_film.dat" --film-from "$film" 2> /dev/null
"$here/lib/figures.sh" "$out" "$film" "$best_run"
"$here/viewer/make-viewer.sh" "$out/teacher_walk.tsv" "$out/walk_teacher.html" "$build"
"$here/viewer/make-viewer.sh" "$out/net_walk.tsv" "$out/walk_net.html" "$build"

log "7. robustness ($robust_trials trials of $robust_walk s per column)"
selected_nets="" noise_nets=""
for dir in "$out"/runs/paper-*; do selected_nets+=" $(walker "$dir")"; done
for dir in "$out"/runs/noise-*; do noise_nets+=" $(walker "$dir")"; done
"$here/robustness.sh" "$tools" "$out" --nets "$selected_nets" --noise-nets "$noise_nets" \
  --trials "$robust_trials" --duration "$robust_walk" $robust_quick

log "8. report"
"$here/lib/report.sh" "$out" "$best_run" | into "$out/report.md"
log "done: $out/report.md"
echo "$out/report.md"
