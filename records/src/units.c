/* Column names of the CSV reader: "<axis>_<unit>" and their SI factors. */
#include "internal.h"

#include <string.h>

typedef struct tsr__unit {
  const char *suffix;
  int angular; /* 1: theta only, 0: x and y only */
  tsr_kind kind;
  double to_si;
} tsr__unit;

static const tsr__unit tsr__units[] = {
    {"m", 0, TSR_DISPLACEMENT, 1.0},
    {"cm", 0, TSR_DISPLACEMENT, 1e-2},
    {"mm", 0, TSR_DISPLACEMENT, 1e-3},
    {"mps2", 0, TSR_ACCELERATION, 1.0},
    {"cmps2", 0, TSR_ACCELERATION, 1e-2},
    {"gal", 0, TSR_ACCELERATION, 1e-2},
    {"g", 0, TSR_ACCELERATION, TSR_G_MPS2},
    {"rad", 1, TSR_DISPLACEMENT, 1.0},
    {"deg", 1, TSR_DISPLACEMENT, TSR__PI / 180.0},
    {"radps2", 1, TSR_ACCELERATION, 1.0},
    {"degps2", 1, TSR_ACCELERATION, TSR__PI / 180.0},
};

int tsr__csv_column(const char *name, int *axis, tsr_kind *kind, double *to_si) {
  static const struct {
    const char *prefix;
    int axis;
  } axes[] = {{"x_", TSK_AXIS_X}, {"y_", TSK_AXIS_Y}, {"theta_", TSK_AXIS_THETA}};
  for (size_t i = 0; i < sizeof axes / sizeof axes[0]; i++) {
    const size_t len = strlen(axes[i].prefix);
    if (strncmp(name, axes[i].prefix, len) != 0) continue;
    for (size_t u = 0; u < sizeof tsr__units / sizeof tsr__units[0]; u++) {
      const tsr__unit *un = &tsr__units[u];
      if (strcmp(name + len, un->suffix) != 0) continue;
      if (un->angular != (axes[i].axis == TSK_AXIS_THETA)) return -1;
      *axis = axes[i].axis;
      *kind = un->kind;
      *to_si = un->to_si;
      return 0;
    }
  }
  return -1;
}
