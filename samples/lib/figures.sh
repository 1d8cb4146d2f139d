#!/usr/bin/env bash
# The pictures of the report, each as PNG and SVG, with gnuplot:
#   fig6_learning_curve    MSE on the learning and generalisation sets per cycle (paper Figure 6)
#   fig7_teacher_gait      side-view filmstrip of the half-ellipse gait, one cycle (Figure 7)
#   fig8_neural_gait       the same for the net's gait (Figure 8)
#   joint_angles           FL hip, knee, ankle of both controllers over three cycles
#   footfalls              bumper (contact) diagram of both controllers
# Each figure's plotted data range goes to figures/NAME.range (x_min x_max
# y_min y_max, as gnuplot saw the data) so that tests can check it.
#   figures.sh OUT FILM_START BEST_RUN   (OUT/figures/{teacher,net}_film.dat from ode-runner --filmstrip)
set -euo pipefail
out=$1 film=$2 best=$3
fig=$out/figures
# The learning set's copy level (its row comes first; tsv-select on the PATH).
copy_level=$(tsv-select "$out/baselines.tsv" --columns copy_inputs_mse --no-header | head -n 1)

plot() {  # $1 = name, $2 = gnuplot commands (after terminal and output are set), $3 = size
  local name=$1 body=$2 size=${3:-1200,700}
  for format in png svg; do
    case $format in
      png) terminal="pngcairo size $size font 'Sans,11'" ;;
      svg) terminal="svg size $size font 'Sans,11' background rgb 'white'" ;;
    esac
    gnuplot -e "set terminal $terminal; set output '$fig/$name.$format.tmp'; $body;
      set print '$fig/$name.range'; print GPVAL_DATA_X_MIN, GPVAL_DATA_X_MAX, GPVAL_DATA_Y_MIN, GPVAL_DATA_Y_MAX"
    mv "$fig/$name.$format.tmp" "$fig/$name.$format"
  done
}

# Figure 6: one colour per run; lines = learning set (every cycle), points =
# generalisation set (every test).
curves="" n=0
for log in "$out"/runs/paper-*/log.tsv; do
  n=$((n + 1)); run=$(basename "$(dirname "$log")")
  curves+="'$log' using 1:3 with lines lw 1.5 lc $n title '$run learning', "
  curves+="'$log' using 1:(\$6 > 0 ? \$6 : NaN) with points pt 7 ps 0.5 lc $n title '$run generalisation', "
done
plot fig6_learning_curve "set datafile separator '\t'; set key autotitle columnhead; set logscale y;
  set format y '10^{%L}'; set xlabel 'cycle'; set ylabel 'MSE (SSE / patterns)';
  set title 'Learning curves: Elman 16-10-12, JE\\_Rprop 0.001 0.01 5 0 (paper settings)';
  set key outside right; set grid;
  set arrow from graph 0, first 0.0106 to graph 1, first 0.0106 nohead dt 2 lc rgb 'black';
  set label 'paper, learning 0.0106' at graph 0.75, first 0.0106 offset 0,-0.7 font ',9';
  set arrow from graph 0, first 0.0182 to graph 1, first 0.0182 nohead dt 3 lc rgb 'black';
  set label 'paper, generalisation 0.0182' at graph 0.45, first 0.0182 offset 0,0.6 font ',9';
  set arrow from graph 0, first $copy_level to graph 1, first $copy_level nohead dt 4 lc rgb 'gray40';
  set label 'copying the inputs $copy_level' at graph 0.75, first $copy_level offset 0,0.6 font ',9';
  set yrange [*<0.005:*];
  plot ${curves%, }"

# Figures 7 and 8: one gait cycle (4 s) in 9 frames, 0.5 s apart
# (ode-runner --filmstrip wrote figures/WALK_film.dat).
film_plot() {  # $1 = name, $2 = data, $3 = title
  plot "$1" "set size ratio -1; set xrange [-0.4:6.4]; set yrange [-0.02:0.5]; unset ytics;
    set xtics ('t+0' 0, 't+0.5 s' 0.75, 't+1' 1.5, 't+1.5' 2.25, 't+2' 3, 't+2.5' 3.75, 't+3' 4.5, 't+3.5' 5.25, 't+4' 6);
    set title '$3'; unset key; set arrow from -0.4,0 to 6.4,0 nohead lc rgb 'gray50';
    plot '$2' using 1:2:(\$3 == 1 ? 0x1f4e9c : 0x9bb4e0) with lines lw 1.5 lc rgb variable" 1600,330
}
film_plot fig7_teacher_gait "$fig/teacher_film.dat" "Half-ellipse gait (teacher), side view, one cycle from t = $film s (dark: left legs)"
film_plot fig8_neural_gait "$fig/net_film.dat" "Neural gait ($best), side view, one cycle from t = $film s (dark: left legs)"

to=$((film + 12))
plot joint_angles "set datafile separator '\t'; set datafile columnheaders; set multiplot layout 3,1 title 'Front left leg: measured joint angles, teacher and net';
  set xrange [$film:$to]; set grid; set ylabel 'hip (deg)';
  plot '$out/teacher_walk.tsv' using 't_s':'measured_FL_hip_deg' with lines lw 2 title 'teacher',
       '$out/net_walk.tsv' using 't_s':'measured_FL_hip_deg' with lines lw 2 dt 2 title 'net';
  set ylabel 'knee (deg)';
  plot '$out/teacher_walk.tsv' using 't_s':'measured_FL_knee_deg' with lines lw 2 title 'teacher',
       '$out/net_walk.tsv' using 't_s':'measured_FL_knee_deg' with lines lw 2 dt 2 title 'net';
  set ylabel 'ankle (deg)'; set xlabel 'gait time (s)';
  plot '$out/teacher_walk.tsv' using 't_s':'measured_FL_ankle_deg' with lines lw 2 title 'teacher',
       '$out/net_walk.tsv' using 't_s':'measured_FL_ankle_deg' with lines lw 2 dt 2 title 'net';
  unset multiplot"

footfall_rows=""
level=8
for walk in teacher net; do
  for leg in FL FR RL RR; do
    footfall_rows+="'$out/${walk}_walk.tsv' using 't_s':(column('bumper_$leg') == 1 ? $level : NaN) with lines lw 8 lc $([ $walk = teacher ] && echo 1 || echo 2) notitle, "
    level=$((level - 1))
  done
  level=$((level - 1))
done
plot footfalls "set datafile separator '\t'; set datafile columnheaders; set xrange [$film:$to]; set yrange [0.5:8.5];
  set ytics ('teacher FL' 8, 'FR' 7, 'RL' 6, 'RR' 5, 'net FL' 3, 'FR' 2, 'RL' 1, 'RR' 0);
  set yrange [-0.5:8.5]; set xlabel 'gait time (s)'; set grid x;
  set title 'Footfalls: paw contact (bumper on), teacher above, net below';
  plot ${footfall_rows%, }"
rm -f "$fig"/*_film.dat
