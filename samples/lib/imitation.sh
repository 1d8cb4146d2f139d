#!/usr/bin/env bash
# The steps beyond.sh and terrain.sh share (sourced, not run): the command
# line, the interrupt trap, DART data, JE_Rprop training with checkpoints,
# the two selections and DAgger rounds. The functions read the caller's
# settings (tools, out, learn_params, init_params, test_interval, cycles,
# save_every, first_checkpoint, select_walk, select_trials, select_seed,
# command_noise, dart_walk, dart_trials, dagger_rounds, dagger_walk) and,
# as text of one item a line so that GNU parallel's shells get them too:
#   select_conditions_text  ode-runner condition labels of the selection walks
#   dart_text               NAME<TAB>SEED<TAB>ode-runner flags, a DART walk each
#   dagger_text             NAME<TAB>SEED<TAB>flags, a DAgger walk each (round r: SEED + 10 r)
# Flags are shell words (quotes allowed: --condition 'stairs 4 cm').
# shellcheck disable=SC2034,SC2154,SC2317  # the caller's settings; loop bodies run through each_line

log() { printf '[%s] %s\n' "$(date +%H:%M:%S)" "$*" >&2; }

# sample_args NAME DEFAULT_OUT "$@": build, out and reduced from
# [BUILD_DIR [OUT_DIR]] [--reduced] (-h: the script's header comment).
sample_args() {
  local name=$1 a positional=()
  build=build out=$2 reduced=0
  shift 2
  for a in "$@"; do
    case $a in
      --reduced) reduced=1 ;;
      -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
      -*) echo "$name: unknown option $a" >&2; exit 1 ;;
      *) positional+=("$a") ;;
    esac
  done
  [ ${#positional[@]} -ge 1 ] && build=${positional[0]}
  [ ${#positional[@]} -ge 2 ] && out=${positional[1]}
  [ -d "$build/tools" ] || { echo "$name: $build/tools: no such folder: build first" >&2; exit 1; }
  tools=$(cd "$build/tools" && pwd)
  for a in ode-teacher elman-net elman-train ode-runner snns-fmt survival-table sweep-merge; do
    [ -x "$tools/$a" ] || { echo "$name: $tools/$a is missing: build first" >&2; exit 1; }
  done
  command -v parallel > /dev/null || { echo "$name: GNU parallel is missing (Debian package parallel)" >&2; exit 1; }
}

# fresh_out NAME: an empty OUT (absolute from here on) whose temporary files
# an interrupt removes, ending the script by the signal.
fresh_out() {
  sample_name=$1
  rm -rf "$out"
  mkdir -p "$out"
  out=$(cd "$out" && pwd)
  trap 'interrupted INT' INT
  trap 'interrupted TERM' TERM
  export SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-$(date +%s)}
}
interrupted() {
  find "$out" -name '*.tmp*' -type f -delete 2> /dev/null
  echo "$sample_name: interrupted; $out is incomplete (a new run rebuilds it)" >&2
  trap - "$1"
  kill -s "$1" $$
}

# each_line TEXT: NAME SEED and the flags as the array `flags`, per line,
# for the loop body given as the rest of the arguments ("$name" "$seed" "${flags[@]}").
each_line() {
  local text=$1 name seed spec flags=()
  shift
  while IFS=$'\t' read -r name seed spec; do
    [ -n "$name" ] || continue
    eval "flags=($spec)"
    "$@" "$name" "$seed"
  done <<< "$text"
}

# dart_data TEACHER SEED FLAGS... -> patterns on stdout: the teacher walks
# with command noise, labelled with its clean targets (a reflex teacher's
# with the inputs reflex_label_flags adds, the terrain teacher's with
# terrain_label_flags').
dart_data() {
  local teacher=$1 seed=$2 labels=()
  shift 2
  # shellcheck disable=SC2206
  case $teacher in
    reflex) labels=($reflex_label_flags) ;;
    terrain) labels=(${terrain_label_flags:-}) ;;
  esac
  "$tools/ode-runner" --controller "$teacher" "${labels[@]}" --command-noise "$command_noise" --trials "$dart_trials" \
    --duration "$dart_walk" --seed "$seed" "$@" --label-patterns - 2> /dev/null
}
# dart_set TEACHER: out/dart_TEACHER_NAME.pat per line of dart_text, and
# out/dart_TEACHER.pat: the teacher's own patterns, then those in order.
dart_set() {
  local teacher=$1 parts=()
  dart_one() { dart_data "$teacher" "$2" "${flags[@]}" > "$out/dart_${teacher}_$1.pat"; parts+=("$out/dart_${teacher}_$1.pat"); }
  each_line "$dart_text" dart_one
  "$tools/snns-fmt" --concat "$out/$teacher.pat" "${parts[@]}" -o "$out/dart_$teacher.pat"
}

# train RUN_DIR NET PATTERNS GEN SEED: the paper's JE_Rprop protocol, checkpoints.
train() {
  mkdir -p "$1"
  # shellcheck disable=SC2086
  "$tools/elman-train" --net "$2" --patterns "$3" --test "$4" --test-interval "$test_interval" --keep best \
    --learn-func JE_Rprop --learn-params $learn_params --init-func JE_Weights --init-params $init_params \
    --seed "$5" --cycles "$cycles" --save-every "$save_every" --save-pattern "$1/ckpt_%04d.net" -o "$1/best.net" \
    --log "$1/log.tsv" --quiet
}
# The checkpoints from first_checkpoint on (all in a reduced run's few).
late_checkpoints() {
  local c n
  for c in "$1"/ckpt_*.net; do
    n=${c##*ckpt_}; n=$((10#${n%.net}))
    [ "$n" -ge "$first_checkpoint" ] && echo "$c"
  done
}
# select_by_distance RUN_DIR: paper.sh's pick, the checkpoint that walks
# farthest undisturbed without falling (else the best epoch's net).
select_by_distance() {
  "$tools/ode-runner" "$1"/ckpt_*.net --duration "$select_walk" --context-init 0.2 --threads 1 \
    --seed "$select_seed" --best "$1/selected.net" --if-none skip --selection "$1/selection.tsv" 2> "$1/selection.log"
  [ -f "$1/selected.net" ] || cp "$1/best.net" "$1/selected.net"
}
# select_by_walks RUN_DIR: the checkpoint with the most walks under the
# selection conditions pooled (seeds apart from the table's), then fewest
# falls, then farthest (ode-runner --best-by walks); none walking: the best
# epoch's net.
select_by_walks() {
  local nets condition_flags=() condition
  mapfile -t nets < <(late_checkpoints "$1")
  while IFS= read -r condition; do condition_flags+=(--condition "$condition"); done <<< "$select_conditions_text"
  "$tools/ode-runner" "${nets[@]}" --duration "$select_walk" --trials "$select_trials" --context-init 0.2 \
    --threads 1 --seed "$select_seed" "${condition_flags[@]}" --summary "$1/selection_walks.tsv" --best-by walks \
    --best "$1/selected.net" --if-none skip --selection "$1/selection.tsv" 2> "$1/selection.log"
  [ -f "$1/selected.net" ] || cp "$1/best.net" "$1/selected.net"
}

# dagger SEED FROM NET GEN DATA [TEACHER]: DAgger from runs/FROM-SEED/selected.net
# into runs/TEACHER-dagger-SEED: round r walks the last round's net (beta =
# 0.5^r) under each line of dagger_text (seed SEED + 10 r) with TEACHER
# (default reflex) labelling, aggregates the patterns (DATA first), retrains
# NET from scratch on them; then the last round's checkpoints are picked by walks.
dagger() {
  local seed=$1 teacher=${6:-reflex} gen=$4 data=$5 r beta net parts
  local dir=$out/runs/$teacher-dagger-$1
  net=$out/runs/$2-$seed/selected.net
  mkdir -p "$dir"
  dagger_one() {
    "$tools/ode-runner" "$net" --labels-from "$teacher" --beta "$beta" --context-init 0.2 --threads 1 \
      --duration "$dagger_walk" --seed $(($2 + 10 * r)) "${flags[@]}" --label-patterns "$dir/round${r}_$1.pat" \
      2> /dev/null
    parts+=("$dir/round${r}_$1.pat")
  }
  for r in $(seq 1 "$dagger_rounds"); do
    beta=$(awk -v r="$r" 'BEGIN { print 0.5 ^ r }')
    parts=()
    each_line "$dagger_text" dagger_one
    "$tools/snns-fmt" --concat "$data" "${parts[@]}" -o "$dir/round${r}.pat"
    data=$dir/round${r}.pat
    rm -rf "$dir/round$r"
    train "$dir/round$r" "$3" "$data" "$gen" "$seed"
    net=$dir/round$r/best.net
  done
  cp "$dir/round$dagger_rounds"/ckpt_*.net "$dir/"
  cp "$dir/round$dagger_rounds/best.net" "$dir/best.net"
  select_by_walks "$dir"
}

# share_settings: the settings and functions above into GNU parallel's shells.
share_settings() {
  export tools out learn_params init_params test_interval cycles save_every first_checkpoint select_walk \
    select_trials select_seed select_conditions_text command_noise dart_walk dart_trials dagger_rounds dagger_walk \
    dagger_text reflex_label_flags terrain_label_flags
  export -f train late_checkpoints select_by_distance select_by_walks dagger each_line
}

# nets_of METHOD: the selected nets of its runs, separated by spaces.
nets_of() { ls "$out"/runs/"$1"-*/selected.net | tr '\n' ' '; }
