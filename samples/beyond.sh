#!/usr/bin/env bash
# Beyond the paper: can a neural gait be more robust than its teacher?
# Teachers, training methods, selection and the robustness table:
#
#   teacher        the paper's half-ellipse teacher (open loop)
#   reflex         the closed-loop teacher: the ellipse plus a posture reflex
#                  (roll, pitch) and touchdown on contact
#   paper          the paper's method: Elman 16-10-12 nets cloned from the
#                  open-loop teacher's walk, picked by an undisturbed walk
#   dart           nets cloned from the open-loop teacher walking with noise
#                  on its commands, pushes and a rough floor (DART), labels its
#                  clean targets; picked by disturbed walks
#   reflex-dart    the same with the reflex teacher and 20-input nets that
#                  also read the body's IMU (roll, pitch, their rates)
#   reflex-dagger  reflex-dart's nets, then DAgger rounds: the net walks
#                  disturbed (mixed with the teacher by beta), the reflex
#                  teacher labels every visited state, the patterns are
#                  aggregated and the net retrained from scratch
#
#   samples/beyond.sh [BUILD_DIR [OUT_DIR]] [--reduced]
#
# Writes OUT_DIR (default out-beyond)/beyond.tsv (method, disturbance,
# trials, survived, walked, mean_distance_m), beyond.md (the tables, with
# 95% Wilson intervals and one-sided Fisher tests against the teacher and
# the reflex teacher, the goal check and a short discussion) and every file
# in between. --reduced: a small, fast version of every step (for CI).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
build=build out=out-beyond reduced=0
positional=()
for a in "$@"; do
  case $a in
    --reduced) reduced=1 ;;
    -h|--help) sed -n '2,26p' "$0"; exit 0 ;;
    -*) echo "beyond.sh: unknown option $a" >&2; exit 1 ;;
    *) positional+=("$a") ;;
  esac
done
[ ${#positional[@]} -ge 1 ] && build=${positional[0]}
[ ${#positional[@]} -ge 2 ] && out=${positional[1]}
tools=$(cd "$build/tools" && pwd)
for t in ode-teacher elman-net elman-train ode-runner snns-fmt survival-table sweep-merge; do
  [ -x "$tools/$t" ] || { echo "beyond.sh: $tools/$t is missing: build first" >&2; exit 1; }
done
command -v parallel > /dev/null || { echo "beyond.sh: GNU parallel is missing (Debian package parallel)" >&2; exit 1; }

# The paper's training protocol (as samples/paper.sh), and this experiment's.
patterns=6000 split=3000 cycles=1000 test_interval=10 save_every=100 seeds="1 2 3 4 5"
first_checkpoint=300   # disturbed selection looks at checkpoints from here on
dart_walk=50 dart_trials=6       # s and walks per DART condition and teacher
dagger_rounds=3 dagger_walk=150  # rounds; s per DAgger condition and round
select_walk=30 select_trials=2   # s and walks per selection condition
trials=40 walk=60                # the table: walks per cell, s each
if [ "$reduced" = 1 ]; then
  patterns=480 split=240 cycles=40 test_interval=10 save_every=20 seeds="1 2" first_checkpoint=20
  dart_walk=12 dart_trials=1 dagger_rounds=1 dagger_walk=12 select_walk=8 select_trials=1 trials=2 walk=8
fi
learn_params="0.001 0.01 5 0"         # JE_Rprop: delta0, delta_max, weight decay 10^-5, teacher forcing
init_params="0.0001 -0.0001 0 1 0.2"  # JE_Weights: forward weights in [-1e-4, 1e-4], context 0.2
# deg, DART's noise on the executed targets: the most the open-loop teacher
# walks 150 s with (at 3 deg it fell after 3.5 s).
command_noise=2
dart_push="--push 5 --push-every 8"   # a 5 N s push in every 8 s, direction drawn
dart_floor="--floor-roughness 0.005"
select_conditions=("push 7 N s" "rough floor 5 mm")  # ode-runner --list-conditions
select_seed=1001                      # selection walks: seeds 1001..., the table's are 1...
conditions="none,push 5 N s,push 7 N s,rough floor 5 mm,rough floor 1 cm,friction 0.2"
jobs=2

rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
log() { printf '[%s] %s\n' "$(date +%H:%M:%S)" "$*" >&2; }
interrupted() {
  find "$out" -name '*.tmp*' -type f -delete 2> /dev/null
  echo "beyond.sh: interrupted; $out is incomplete (a new run rebuilds it)" >&2
  trap - "$1"
  kill -s "$1" $$
}
trap 'interrupted INT' INT
trap 'interrupted TERM' TERM
export SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-$(date +%s)}

log "1. teachers: $patterns patterns each ($split learning), the open-loop and the reflex teacher"
"$tools/ode-teacher" --patterns "$patterns" --split "$split" -o "$out/ellipse.pat" --test "$out/ellipse_gen.pat" \
  --summary "$out/ellipse_teacher.tsv" 2> "$out/ellipse_teacher.log"
"$tools/ode-teacher" --teacher reflex --imu --patterns "$patterns" --split "$split" -o "$out/reflex.pat" \
  --test "$out/reflex_gen.pat" --summary "$out/reflex_teacher.tsv" 2> "$out/reflex_teacher.log"

log "2. DART: each teacher walks with ${command_noise} deg of command noise, pushes and a rough floor"
dart_data() {  # TEACHER SEED FLAGS... -> patterns on stdout
  local teacher=$1 seed=$2 imu=""
  shift 2
  [ "$teacher" = reflex ] && imu=--label-imu
  "$tools/ode-runner" --controller "$teacher" $imu --command-noise "$command_noise" --trials "$dart_trials" \
    --duration "$dart_walk" --seed "$seed" "$@" --label-patterns - 2> /dev/null
}
for teacher in ellipse reflex; do
  # shellcheck disable=SC2086
  dart_data "$teacher" 101 $dart_push > "$out/dart_${teacher}_push.pat"
  # shellcheck disable=SC2086
  dart_data "$teacher" 111 $dart_floor > "$out/dart_${teacher}_floor.pat"
  "$tools/snns-fmt" --concat "$out/$teacher.pat" "$out/dart_${teacher}_push.pat" "$out/dart_${teacher}_floor.pat" \
    -o "$out/dart_$teacher.pat"
done

"$tools/elman-net" --inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH --output-act Act_IdentityPlusBias \
  --name gait -o "$out/gait16.net"
"$tools/elman-net" --inputs 20 --hidden 10 --outputs 12 --hidden-act Act_TanH --output-act Act_IdentityPlusBias \
  --name gait -o "$out/gait20.net"

# train RUN_DIR NET PATTERNS GEN SEED: the paper's JE_Rprop protocol, checkpoints.
train() {
  mkdir -p "$1"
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
  local nets conditions=() condition
  mapfile -t nets < <(late_checkpoints "$1")
  for condition in "${select_conditions[@]}"; do conditions+=(--condition "$condition"); done
  "$tools/ode-runner" "${nets[@]}" --duration "$select_walk" --trials "$select_trials" --context-init 0.2 \
    --threads 1 --seed "$select_seed" "${conditions[@]}" --summary "$1/selection_walks.tsv" --best-by walks \
    --best "$1/selected.net" --if-none skip --selection "$1/selection.tsv" 2> "$1/selection.log"
  [ -f "$1/selected.net" ] || cp "$1/best.net" "$1/selected.net"
}
export tools learn_params init_params test_interval cycles save_every select_walk select_seed select_trials \
  first_checkpoint out command_noise dagger_walk
export -f train late_checkpoints select_by_distance select_by_walks
select_conditions_text=$(printf '%s\n' "${select_conditions[@]}")
export select_conditions_text

log "3. training: JE_Rprop, $cycles cycles, seeds $seeds: paper, dart, reflex-dart; selection"
# shellcheck disable=SC2086
parallel -j "$jobs" --halt soon,fail=1 '
  mapfile -t select_conditions <<< "$select_conditions_text"
  case {1} in
    paper) train "$out/runs/paper-{2}" "$out/gait16.net" "$out/ellipse.pat" "$out/ellipse_gen.pat" {2}
           select_by_distance "$out/runs/paper-{2}" ;;
    dart) train "$out/runs/dart-{2}" "$out/gait16.net" "$out/dart_ellipse.pat" "$out/ellipse_gen.pat" {2}
          select_by_walks "$out/runs/dart-{2}" ;;
    reflex-dart) train "$out/runs/reflex-dart-{2}" "$out/gait20.net" "$out/dart_reflex.pat" "$out/reflex_gen.pat" {2}
                 select_by_walks "$out/runs/reflex-dart-{2}" ;;
  esac' ::: paper dart reflex-dart ::: $seeds

log "4. DAgger: $dagger_rounds rounds per seed from reflex-dart's nets"
# dagger SEED: round r walks the last round's net (beta = 0.5^r) pushed and
# on a rough floor with the reflex teacher labelling, aggregates, retrains.
dagger() {
  local seed=$1 dir=$out/runs/reflex-dagger-$1 r beta data net
  mkdir -p "$dir"
  data=$out/dart_reflex.pat
  net=$out/runs/reflex-dart-$seed/selected.net
  for r in $(seq 1 "$dagger_rounds"); do
    beta=$(awk -v r="$r" 'BEGIN { print 0.5 ^ r }')
    # shellcheck disable=SC2086
    "$tools/ode-runner" "$net" --labels-from reflex --beta "$beta" --context-init 0.2 --threads 1 \
      --duration "$dagger_walk" --seed $((200 + 10 * r)) --push 5 --push-every 8 \
      --label-patterns "$dir/round${r}_push.pat" 2> /dev/null
    "$tools/ode-runner" "$net" --labels-from reflex --beta "$beta" --context-init 0.2 --threads 1 \
      --duration "$dagger_walk" --seed $((201 + 10 * r)) --floor-roughness 0.005 \
      --label-patterns "$dir/round${r}_floor.pat" 2> /dev/null
    "$tools/snns-fmt" --concat "$data" "$dir/round${r}_push.pat" "$dir/round${r}_floor.pat" -o "$dir/round${r}.pat"
    data=$dir/round${r}.pat
    rm -rf "$dir/round$r"
    train "$dir/round$r" "$out/gait20.net" "$data" "$out/reflex_gen.pat" "$seed"
    net=$dir/round$r/best.net
  done
  cp "$dir/round$dagger_rounds"/ckpt_*.net "$dir/"
  cp "$dir/round$dagger_rounds/best.net" "$dir/best.net"
  mapfile -t select_conditions <<< "$select_conditions_text"
  select_by_walks "$dir"
}
export dagger_rounds
export -f dagger
# shellcheck disable=SC2086
parallel -j "$jobs" --halt soon,fail=1 dagger ::: $seeds

log "5. the table: $trials walks of $walk s per cell"
nets_of() { ls "$out"/runs/"$1"-*/selected.net | tr '\n' ' '; }
"$here/robustness.sh" "$tools" "$out" --trials "$trials" --duration "$walk" --only "$conditions" --jobs "$jobs" \
  --column teacher=ellipse --column reflex=reflex --column "paper=$(nets_of paper)" \
  --column "dart=$(nets_of dart)" --column "reflex-dart=$(nets_of reflex-dart)" \
  --column "reflex-dagger=$(nets_of reflex-dagger)"

log "6. beyond.tsv and beyond.md"
methods=teacher,reflex,paper,dart,reflex-dart,reflex-dagger
labels=(--label "teacher=half-ellipse teacher" --label "reflex=reflex teacher" --label "paper=paper nets"
        --label "dart=DART nets" --label "reflex-dart=reflex DART nets (IMU)"
        --label "reflex-dagger=reflex DAgger nets (IMU)")
"$tools/survival-table" "$out/robustness.tsv" --methods "$methods" "${labels[@]}" --baseline teacher \
  --also-against reflex --goal "push 7 N s,rough floor 5 mm" --tsv "$out/beyond.tsv" --md "$out/beyond_tables.md"
{
  cat <<MD
# Beyond the paper: a neural gait more robust than its teacher?

Every number below was measured in this run (\`samples/beyond.sh\`; files in this
folder). Walks of $walk s, $trials per cell (the teachers: seeds 1-$trials; five nets per
method, $(( (trials + 4) / 5 )) seeds each); nets were picked on other seeds ($select_seed on).

Methods:
- **half-ellipse teacher**: the paper's teacher, open loop.
- **reflex teacher**: the ellipse with a posture reflex (stance paws higher on the
  side and end of the body that is high, from roll, pitch and their rates) and
  touchdown on contact (\`ode-runner --controller reflex\`).
- **paper nets**: Elman 16-10-12 cloned from the open-loop teacher's walk with
  JE_Rprop, the checkpoint that walks farthest undisturbed (as \`samples/paper.sh\`).
- **DART nets**: cloned from the open-loop teacher walking with ${command_noise}° of noise on
  its executed targets, a 5 N·s push in every 8 s and a 5 mm rough floor, labelled
  with its clean targets; the checkpoint with the most walks under 7 N·s pushes and
  on the 5 mm floor (selection seeds).
- **reflex DART nets (IMU)**: the same with the reflex teacher, and 20-input nets that
  also read roll, pitch and their rates.
- **reflex DAgger nets (IMU)**: reflex DART's nets, then $dagger_rounds DAgger round(s): the net
  walks pushed and on the rough floor (the teacher's targets executed with
  probability beta = 0.5^round), the reflex teacher labels every visited state,
  the patterns are aggregated and the net retrained; picked as DART's.

MD
  cat "$out/beyond_tables.md"
  cat <<'MD'

## Discussion

The open-loop teacher's label depends only on the gait clock, so imitating it
under disturbance (DART with that teacher) can only teach the nominal gait
again from off-nominal states; the reflex teacher's labels carry recovery, and
the IMU lets a net see what the reflex reacts to. The goal check above says
which method, if any, survives at least as often as the open-loop teacher in
every column and significantly more often under 7 N·s pushes and on the 5 mm
floor, at 90% of its undisturbed pace.
MD
} > "$out/beyond.md.tmp"
mv "$out/beyond.md.tmp" "$out/beyond.md"
log "done: $out/beyond.md"
echo "$out/beyond.md"
