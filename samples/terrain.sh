#!/usr/bin/env bash
# Beyond the paper, rung 2 (issue 23): stairs, ramps, rough floors and
# kicks. beyond.sh's teachers and methods, trained on data that includes the
# new conditions, picked by walks under them, and the table on seeds no other
# step uses:
#
#   teacher        the paper's half-ellipse teacher (open loop)
#   reflex         the closed-loop reflex teacher
#   paper          Elman nets cloned from the open-loop teacher's walk, picked
#                  by an undisturbed walk
#   dart           nets cloned from the open-loop teacher walking with command
#                  noise under the training conditions (DART), picked by walks
#                  under the selection conditions
#   reflex-dart    the same with the reflex teacher, nets with reflex_inputs
#                  inputs (the IMU's among them)
#   reflex-dagger  reflex-dart's nets, then DAgger rounds under the training
#                  conditions, the reflex teacher labelling
#   terrain        the terrain teacher (ode-runner --controller terrain)
#   terrain-dart, terrain-dagger  the same with the terrain teacher, nets
#                  with terrain_inputs inputs (IMU, contact forces, acceleration)
#
#   samples/terrain.sh [BUILD_DIR [OUT_DIR]] [--reduced]
#
# Writes OUT_DIR (default out-terrain)/terrain.tsv (method, disturbance,
# trials, survived, walked, mean_distance_m, crossed: the walks over the
# whole flight, NA without stairs or a ramp), terrain.md (the tables with 95%
# Wilson intervals, one-sided Fisher tests against the teachers, the goal
# and the seeds), seeds.tsv (purpose, first, last: every seed range used)
# and every file in between. --reduced: a small, fast version of every step
# (for CI; its walks are too short to reach the flights).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=samples/lib/imitation.sh
. "$here/lib/imitation.sh"
sample_args terrain.sh out-terrain "$@"

# ---- The lead's settings: more teachers and the reflex nets' inputs ----------
# More teacher columns, NAME=CONTROLLER (ode-runner --controller), shown after
# the reflex teacher and tested against as the two teachers are (Fisher, not
# judged by the goal), e.g. extra_teachers=(terrain=terrain) for the terrain
# teacher (robot::TerrainTeacher) once it is tuned.
extra_teachers=(terrain=terrain)
# The reflex methods' nets: their input count (lib/control/gait_io.h,
# InputLayout: the first groups of sensor_groups(); 20 = the 12 angles, the 4
# bumpers and the IMU's roll, pitch and their rates), the ode-teacher flags
# that write those inputs and the ode-runner flags that label DART's walks
# with them. A net's walk takes its layout from its input count.
reflex_inputs=20
reflex_teacher_flags=(--imu)
reflex_label_flags=--label-imu
# The terrain teacher's nets (terrain-dart, terrain-dagger): they also feel
# the paws' contact forces and the body's acceleration (27 inputs).
terrain_inputs=27
terrain_teacher_flags=(--sensors accel)
terrain_label_flags="--label-sensors accel"
# ------------------------------------------------------------------------------

# The paper's training protocol (as samples/paper.sh), and this experiment's.
patterns=6000 split=3000 cycles=1000 test_interval=10 save_every=100 seeds="1 2 3 4 5"
first_checkpoint=300   # disturbed selection looks at checkpoints from here on
dart_walk=50 dart_trials=6       # s and walks per DART condition and teacher
dagger_rounds=3 dagger_walk=150  # rounds; s per DAgger condition and round
select_walk=40 select_trials=2   # s (past the flights at the teacher's pace) and walks per selection condition
trials=40 walk=60                # the table: walks per cell, s each
if [ "$reduced" = 1 ]; then
  patterns=480 split=240 cycles=40 test_interval=10 save_every=20 seeds="1 2" first_checkpoint=20
  dart_walk=6 dart_trials=1 dagger_rounds=1 dagger_walk=6 select_walk=5 select_trials=1 trials=2 walk=5
fi
learn_params="0.001 0.01 5 0"         # JE_Rprop: delta0, delta_max, weight decay 10^-5, teacher forcing
init_params="0.0001 -0.0001 0 1 0.2"  # JE_Weights: forward weights in [-1e-4, 1e-4], context 0.2
command_noise=2  # deg, DART's noise on the executed targets (beyond.sh's)
# The training conditions: DART's teacher walks and DAgger's net walks under
# each, as ode-runner flags (DART adds command noise, so no named condition).
train_conditions=(
  "push|--push 5 --push-every 8"        # a 5 N s push in every 8 s, direction drawn
  "floor|--floor-roughness 0.005"       # rough floor 5 mm
  "stairs|--stairs 4"                   # stairs 4 cm
  "ramp|--ramp 10"                      # ramp 10 deg
  "rough|--floor-roughness 0.03"        # rough floor 3 cm
  "kick|--kick 1.0 --kick-every 15"     # kick 1.0 m/s
)
select_conditions=("stairs 4 cm" "ramp 10 deg" "rough floor 3 cm" "kick 1.0 m/s")  # ode-runner --list-conditions
# Seeds (seeds.tsv): 1-100 are kept for tuning the teachers and methods by
# hand, DART's walks take 101 + 10 i on, DAgger's 200 + i + 10 r (condition
# i, round r), selection 1001 on, the table 5001 on.
tune_first=1 tune_last=100 dart_seed=101 dagger_seed=200 select_seed=1001 table_seed=5001
table_conditions="none,push 7 N s,rough floor 1 cm,rough floor 2 cm,rough floor 3 cm,rough floor 5 cm,stairs 2 cm,\
stairs 4 cm,stairs 6 cm,ramp 5 deg,ramp 10 deg,kick 0.5 m/s,kick 1.0 m/s,kick 1.5 m/s"
new_conditions="rough floor 2 cm,rough floor 3 cm,rough floor 5 cm,stairs 2 cm,stairs 4 cm,stairs 6 cm,\
ramp 5 deg,ramp 10 deg,kick 0.5 m/s,kick 1.0 m/s,kick 1.5 m/s"
# The goal (issue 23), as survival-table's requirements.
goal=(--require "crossed:stairs 4 cm>=36" --require "survived:kick 1.0 m/s>=36"
      --require "survived:rough floor 3 cm>=36" --at-least-as reflex --significant 2
      --significant-in "$new_conditions" --pace 0.95)
jobs=2

if [ "${#train_conditions[@]}" -gt 10 ] || [ "$dagger_rounds" -gt 9 ] || [ "$dart_trials" -gt 10 ]; then
  echo "terrain.sh: the seed ranges hold 10 conditions, 10 DART walks and 9 DAgger rounds" >&2
  exit 1
fi
dart_text="" dagger_text=""
for i in "${!train_conditions[@]}"; do
  name=${train_conditions[$i]%%|*} spec=${train_conditions[$i]#*|}
  dart_text+="$name"$'\t'"$((dart_seed + 10 * i))"$'\t'"$spec"$'\n'
  dagger_text+="$name"$'\t'"$((dagger_seed + i))"$'\t'"$spec"$'\n'
done
select_conditions_text=$(printf '%s\n' "${select_conditions[@]}")

fresh_out terrain.sh

# seeds.tsv: every range of seeds a step walks, so that a test (and a
# reader) can see the table's are apart from all others.
{
  printf 'purpose\tfirst\tlast\n'
  printf 'tuning the teachers and methods (by hand, not here)\t%s\t%s\n' "$tune_first" "$tune_last"
  printf 'teacher patterns (undisturbed)\t1\t1\n'
  for i in "${!train_conditions[@]}"; do
    name=${train_conditions[$i]%%|*}
    printf 'DART %s\t%s\t%s\n' "$name" "$((dart_seed + 10 * i))" "$((dart_seed + 10 * i + dart_trials - 1))"
    for r in $(seq 1 "$dagger_rounds"); do
      printf 'DAgger round %s %s\t%s\t%s\n' "$r" "$name" "$((dagger_seed + i + 10 * r))" "$((dagger_seed + i + 10 * r))"
    done
  done
  printf 'selection\t%s\t%s\n' "$select_seed" "$((select_seed + select_trials - 1))"
  printf 'table\t%s\t%s\n' "$table_seed" "$((table_seed + trials - 1))"
} > "$out/seeds.tsv.tmp"
mv "$out/seeds.tsv.tmp" "$out/seeds.tsv"

log "1. teachers: $patterns patterns each ($split learning), the open-loop, the reflex and the terrain teacher"
"$tools/ode-teacher" --patterns "$patterns" --split "$split" -o "$out/ellipse.pat" --test "$out/ellipse_gen.pat" \
  --summary "$out/ellipse_teacher.tsv" 2> "$out/ellipse_teacher.log"
"$tools/ode-teacher" --teacher reflex "${reflex_teacher_flags[@]}" --patterns "$patterns" --split "$split" \
  -o "$out/reflex.pat" --test "$out/reflex_gen.pat" --summary "$out/reflex_teacher.tsv" 2> "$out/reflex_teacher.log"
"$tools/ode-teacher" --teacher terrain "${terrain_teacher_flags[@]}" --patterns "$patterns" --split "$split" \
  -o "$out/terrain.pat" --test "$out/terrain_gen.pat" --summary "$out/terrain_teacher.tsv" 2> "$out/terrain_teacher.log"

log "2. DART: each teacher walks with ${command_noise} deg of command noise under ${#train_conditions[@]} conditions"
for teacher in ellipse reflex terrain; do dart_set "$teacher"; done
"$tools/elman-net" --inputs 16 --hidden 10 --outputs 12 --hidden-act Act_TanH --output-act Act_IdentityPlusBias \
  --name gait -o "$out/gait16.net"
"$tools/elman-net" --inputs "$reflex_inputs" --hidden 10 --outputs 12 --hidden-act Act_TanH \
  --output-act Act_IdentityPlusBias --name gait -o "$out/gait$reflex_inputs.net"
reflex_net=$out/gait$reflex_inputs.net
"$tools/elman-net" --inputs "$terrain_inputs" --hidden 10 --outputs 12 --hidden-act Act_TanH \
  --output-act Act_IdentityPlusBias --name gait -o "$out/gait$terrain_inputs.net"
terrain_net=$out/gait$terrain_inputs.net
export reflex_net terrain_net
share_settings

log "3. training: JE_Rprop, $cycles cycles, seeds $seeds: paper, dart, reflex-dart, terrain-dart; selection"
# shellcheck disable=SC2086,SC2016
parallel -j "$jobs" --halt soon,fail=1 '
  case {1} in
    paper) train "$out/runs/paper-{2}" "$out/gait16.net" "$out/ellipse.pat" "$out/ellipse_gen.pat" {2}
           select_by_distance "$out/runs/paper-{2}" ;;
    dart) train "$out/runs/dart-{2}" "$out/gait16.net" "$out/dart_ellipse.pat" "$out/ellipse_gen.pat" {2}
          select_by_walks "$out/runs/dart-{2}" ;;
    reflex-dart) train "$out/runs/reflex-dart-{2}" "$reflex_net" "$out/dart_reflex.pat" "$out/reflex_gen.pat" {2}
                 select_by_walks "$out/runs/reflex-dart-{2}" ;;
    terrain-dart) train "$out/runs/terrain-dart-{2}" "$terrain_net" "$out/dart_terrain.pat" "$out/terrain_gen.pat" {2}
                  select_by_walks "$out/runs/terrain-dart-{2}" ;;
  esac' ::: paper dart reflex-dart terrain-dart ::: $seeds

log "4. DAgger: $dagger_rounds rounds per seed from reflex-dart's and terrain-dart's nets"
# shellcheck disable=SC2086,SC2016
parallel -j "$jobs" --halt soon,fail=1 '
  case {1} in
    reflex) dagger {2} reflex-dart "$reflex_net" "$out/reflex_gen.pat" "$out/dart_reflex.pat" reflex ;;
    terrain) dagger {2} terrain-dart "$terrain_net" "$out/terrain_gen.pat" "$out/dart_terrain.pat" terrain ;;
  esac' ::: reflex terrain ::: $seeds

# The teachers' columns and what survival-table makes of them: the extra
# teachers after the reflex teacher, each also a baseline of the Fisher tests.
teacher_columns=(--column teacher=ellipse --column reflex=reflex)
methods=teacher,reflex
labels=(--label "teacher=half-ellipse teacher" --label "reflex=reflex teacher")
against=(--also-against reflex)
for spec in "${extra_teachers[@]}"; do
  teacher_columns+=(--column "$spec")
  methods+=,${spec%%=*}
  labels+=(--label "${spec%%=*}=${spec%%=*} teacher")
  against+=(--also-against "${spec%%=*}")
done
methods+=,paper,dart,reflex-dart,reflex-dagger,terrain-dart,terrain-dagger
labels+=(--label "paper=paper nets" --label "dart=DART nets" --label "reflex-dart=reflex DART nets ($reflex_inputs inputs)"
         --label "reflex-dagger=reflex DAgger nets ($reflex_inputs inputs)"
         --label "terrain-dart=terrain DART nets ($terrain_inputs inputs)"
         --label "terrain-dagger=terrain DAgger nets ($terrain_inputs inputs)")

log "5. the table: $trials walks of $walk s per cell, seeds $table_seed on"
"$here/robustness.sh" "$tools" "$out" --trials "$trials" --duration "$walk" --only "$table_conditions" --jobs "$jobs" \
  --seed "$table_seed" "${teacher_columns[@]}" --column "paper=$(nets_of paper)" \
  --column "dart=$(nets_of dart)" --column "reflex-dart=$(nets_of reflex-dart)" \
  --column "reflex-dagger=$(nets_of reflex-dagger)" --column "terrain-dart=$(nets_of terrain-dart)" \
  --column "terrain-dagger=$(nets_of terrain-dagger)"

log "6. terrain.tsv and terrain.md"
"$tools/survival-table" "$out/robustness.tsv" --methods "$methods" "${labels[@]}" --baseline teacher \
  "${against[@]}" "${goal[@]}" --tsv "$out/terrain.tsv" --md "$out/terrain_tables.md"
nets_per_method=$(wc -w <<< "$seeds")
extra_teacher_lines=""
for spec in "${extra_teachers[@]}"; do
  extra_teacher_lines+=$'\n'"- **${spec%%=*} teacher**: ode-runner's \`--controller ${spec#*=}\`."
done
{
  cat <<MD
# Stairs, ramps, rough floors and kicks

Every number below was measured in this run (\`samples/terrain.sh\`; files in this
folder). Walks of $walk s, $trials per cell (the teachers: seeds $table_seed-$((table_seed + trials - 1)); $nets_per_method nets per
method, $(( (trials + nets_per_method - 1) / nets_per_method )) seeds each). A walk *crossed* a flight of stairs or a ramp
when it did not fall and its body centre got past the flight's end by the rear paws' trail,
so that the whole robot is back on the floor.

Methods (as \`samples/beyond.sh\`, trained on data that includes the new conditions):
- **half-ellipse teacher**: the paper's teacher, open loop.
- **reflex teacher**: the ellipse with a posture reflex and touchdown on contact.$extra_teacher_lines
- **paper nets**: Elman 16-10-12 cloned from the open-loop teacher's walk, the checkpoint
  that walks farthest undisturbed.
- **DART nets**: cloned from the open-loop teacher walking with ${command_noise}° of command noise under
  each training condition ($(printf '%s; ' "${train_conditions[@]#*|}" | sed 's/; $//')),
  labelled with its clean targets; the checkpoint with the most walks under
  $(printf '%s, ' "${select_conditions[@]}" | sed 's/, $//') (selection seeds).
- **reflex DART nets**: the same with the reflex teacher and $reflex_inputs-input nets.
- **reflex DAgger nets**: reflex DART's nets, then $dagger_rounds DAgger round(s) under the same
  training conditions (beta = 0.5^round), the reflex teacher labelling; picked as DART's.
- **terrain DART nets**, **terrain DAgger nets**: the same with the terrain teacher
  (robot::TerrainTeacher: the reflex teacher's rules on a crouched ellipse of its own) and
  $terrain_inputs-input nets (the IMU, each paw's contact force, the body's acceleration).

## Seeds

Which seeds did what (\`seeds.tsv\`); the table's are apart from every other range.

| purpose | first | last |
| --- | --- | --- |
MD
  tail -n +2 "$out/seeds.tsv" | while IFS=$'\t' read -r purpose first last; do
    printf '| %s | %s | %s |\n' "$purpose" "$first" "$last"
  done
  echo
  cat "$out/terrain_tables.md"
} > "$out/terrain.md.tmp"
mv "$out/terrain.md.tmp" "$out/terrain.md"
log "done: $out/terrain.md"
echo "$out/terrain.md"
