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
# shellcheck source=samples/lib/imitation.sh
. "$here/lib/imitation.sh"
sample_args beyond.sh out-beyond "$@"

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
# DART's walks and DAgger's (lib/imitation.sh): name, seed (DAgger's round r
# adds 10 r), flags.
dart_text=$'push\t101\t'"$dart_push"$'\nfloor\t111\t'"$dart_floor"
dagger_text=$'push\t200\t'"$dart_push"$'\nfloor\t201\t'"$dart_floor"
reflex_label_flags=--label-imu  # the reflex teacher's DART patterns: with the IMU, as gait20's inputs
select_seed=1001                      # selection walks: seeds 1001..., the table's are 1...
conditions="none,push 5 N s,push 7 N s,rough floor 5 mm,rough floor 1 cm,friction 0.2"
jobs=2

fresh_out beyond.sh

log "1. teachers: $patterns patterns each ($split learning), the open-loop and the reflex teacher"
"$tools/ode-teacher" --patterns "$patterns" --split "$split" -o "$out/ellipse.pat" --test "$out/ellipse_gen.pat" \
  --summary "$out/ellipse_teacher.tsv" 2> "$out/ellipse_teacher.log"
"$tools/ode-teacher" --teacher reflex --imu --patterns "$patterns" --split "$split" -o "$out/reflex.pat" \
  --test "$out/reflex_gen.pat" --summary "$out/reflex_teacher.tsv" 2> "$out/reflex_teacher.log"

log "2. DART: each teacher walks with ${command_noise} deg of command noise, pushes and a rough floor"
for teacher in ellipse reflex; do dart_set "$teacher"; done

"$tools/elman-net" --inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH --output-act Act_IdentityPlusBias \
  --name gait -o "$out/gait16.net"
"$tools/elman-net" --inputs 20 --hidden 10 --outputs 12 --hidden-act Act_TanH --output-act Act_IdentityPlusBias \
  --name gait -o "$out/gait20.net"

select_conditions_text=$(printf '%s\n' "${select_conditions[@]}")
share_settings

log "3. training: JE_Rprop, $cycles cycles, seeds $seeds: paper, dart, reflex-dart; selection"
# shellcheck disable=SC2086,SC2016
parallel -j "$jobs" --halt soon,fail=1 '
  case {1} in
    paper) train "$out/runs/paper-{2}" "$out/gait16.net" "$out/ellipse.pat" "$out/ellipse_gen.pat" {2}
           select_by_distance "$out/runs/paper-{2}" ;;
    dart) train "$out/runs/dart-{2}" "$out/gait16.net" "$out/dart_ellipse.pat" "$out/ellipse_gen.pat" {2}
          select_by_walks "$out/runs/dart-{2}" ;;
    reflex-dart) train "$out/runs/reflex-dart-{2}" "$out/gait20.net" "$out/dart_reflex.pat" "$out/reflex_gen.pat" {2}
                 select_by_walks "$out/runs/reflex-dart-{2}" ;;
  esac' ::: paper dart reflex-dart ::: $seeds

log "4. DAgger: $dagger_rounds rounds per seed from reflex-dart's nets"
# shellcheck disable=SC2086,SC2016
parallel -j "$jobs" --halt soon,fail=1 \
  'dagger {} reflex-dart "$out/gait20.net" "$out/reflex_gen.pat" "$out/dart_reflex.pat"' ::: $seeds

log "5. the table: $trials walks of $walk s per cell"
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
