#ifndef ELMAN_EXPORT_ENTRY_V1
#define ELMAN_EXPORT_ENTRY_V1
/* The table through which a host program uses an exported net that it loads
 * at run time (dlopen, then dlsym(handle, "NAME_entry")): ode-runner's
 * --controller plugin. Version 1. */
#include <stddef.h>

typedef struct elman_export_entry {
  int abi_version; /* 1 */
  int inputs;      /* NAME_INPUTS */
  int outputs;     /* NAME_OUTPUTS */
  size_t state_size; /* sizeof(NAME_state): the host allocates the states */
  void (*reset)(void *state);
  void (*step)(void *state, const float *in, float *out);
} elman_export_entry;
#endif
