/* Replays a sequence through an exported net (elman-export --format c): reads
 * NET_INPUTS floats per row from stdin, steps the net from NET_reset, prints
 * each step's outputs as elman-test --outputs does (TSV, %.9g). Compiled by
 * the export tests with -DNET=name -DNET_HEADER='"name.h"'. */
#include <stdio.h>

#include NET_HEADER

#define GLUE2(a, b) a##b
#define GLUE(a, b) GLUE2(a, b)

int main(void)
{
  GLUE(NET, _state) s;
  float in[GLUE(NET, _INPUTS)];
  float out[GLUE(NET, _OUTPUTS)];
  GLUE(NET, _reset)(&s);
  for (;;) {
    int i;
    for (i = 0; i < GLUE(NET, _INPUTS); ++i)
      if (scanf("%f", &in[i]) != 1) return i == 0 && feof(stdin) ? 0 : 1;
    GLUE(NET, _step)(&s, in, out);
    for (i = 0; i < GLUE(NET, _OUTPUTS); ++i) printf(i ? "\t%.9g" : "%.9g", (double)out[i]);
    printf("\n");
  }
}
