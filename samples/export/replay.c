/* A tiny standalone program around an exported net (elman-export --format c
 * --name gait): reads 16 inputs per line from stdin, one control step each,
 * and prints the 12 outputs as elman-test --outputs does. Numbers are read
 * as double and rounded to float, as SNNS reads pattern files.
 *   cc -std=c99 -O2 -ffp-contract=off replay.c gait.c -o replay -lm */
#include <stdio.h>

#include "gait.h"

int main(void)
{
  gait_state robot;
  float in[gait_INPUTS], out[gait_OUTPUTS];
  double x;
  int i;
  gait_reset(&robot);
  for (;;) {
    for (i = 0; i < gait_INPUTS; ++i) {
      if (scanf("%lf", &x) != 1) return i == 0 && feof(stdin) ? 0 : 1;
      in[i] = (float)x;
    }
    gait_step(&robot, in, out);
    for (i = 0; i < gait_OUTPUTS; ++i) printf(i ? "\t%.9g" : "%.9g", (double)out[i]);
    printf("\n");
  }
}
