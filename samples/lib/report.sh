#!/usr/bin/env bash
# report.md for paper.sh's output folder (tsv-select on the PATH).
set -euo pipefail
out=$1 best=$2
# Column NAME of the walk summary FILE (one row).
col() { tsv-select "$1" --columns "$2" --no-header; }
# The teacher's walk options as ode-teacher --settings wrote them.
setting() { tsv-select "$out/teacher_settings.tsv" --where option="$1" --columns value --no-header; }
cat <<MD
# Neural gait control, reproduced

Teacher, networks, training and walks are this project's own tools; every number
below was measured in this run (files in this folder).

## The teacher

The half-ellipse gait (T = $(setting period) s, l = $(setting length) cm, h = $(setting height) cm, $(setting gait)) with the \`$(setting ik)\` leg IK and the
motor law of Eq. 5, walked $(col "$out/teacher.tsv" sim_seconds) s in ODE:
$(col "$out/teacher.tsv" distance_m) m toward the head, lateral drift $(col "$out/teacher.tsv" lateral_drift_m) m,
max roll $(col "$out/teacher.tsv" max_roll_deg)°, max pitch $(col "$out/teacher.tsv" max_pitch_deg)°,
fell: $(col "$out/teacher.tsv" fell). Its walk gives \`learn.pat\` (learning set) and \`gen.pat\`
(generalisation set), 16 inputs (12 joint angles, 4 bumpers) and 12 outputs (the next
joint angles), scaled to [-1, 1].

![Figure 7](figures/fig7_teacher_gait.png)

## Table 5

Elman nets 16-10-12 trained with JE_Rprop for the paper's settings; the best
epoch is the tested cycle (every 10) with the lowest generalisation error. Each net
then walked the robot closed loop; "checkpoint picked by walking" is the checkpoint
(saved every few hundred cycles) that walked farthest without falling in a short walk.

$(cat "$out/table5.md")

Our data is noise-free and exactly periodic, so our errors are far below the paper's;
the paper's numbers are a reference, not a target.

![Figure 6](figures/fig6_learning_curve.png)

## The neural gait

The net shown is \`$best\`.

![Figure 8](figures/fig8_neural_gait.png)

![Joint angles](figures/joint_angles.png)

![Footfalls](figures/footfalls.png)

Watch the walks (self-contained pages, side and top view, with bumper and joint
traces): [the teacher](walk_teacher.html), [the net](walk_net.html).

## Robustness

$(cat "$out/robustness.md")

## Beyond the paper

Whether a net can be more robust than its teacher (DART, DAgger, a closed-loop
teacher, IMU inputs, selection by robustness; 40 walks per cell with Wilson
intervals and Fisher tests) is \`samples/beyond.sh\`'s experiment: it writes
\`beyond.md\` and \`beyond.tsv\` into its own folder (default \`out-beyond/\`); the
README's section "Beyond the paper" has its measured table.
MD
