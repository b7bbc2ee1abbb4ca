/* A growing array of doubles: readers never allocate more than the values
 * they have actually read (times two), whatever a header claims. */
#include "internal.h"

#include <stdlib.h>

int tsr__vec_push(tsr__vec *vec, double x) {
  if (vec->n == vec->cap) {
    if (vec->cap >= TSR_MAX_SAMPLES) return TSR_ERANGE;
    size_t cap = vec->cap ? 2 * vec->cap : 1024;
    if (cap > TSR_MAX_SAMPLES) cap = TSR_MAX_SAMPLES;
    double *v = realloc(vec->v, cap * sizeof *v);
    if (!v) return TSR_ENOMEM;
    vec->v = v;
    vec->cap = cap;
  }
  vec->v[vec->n++] = x;
  return TSR_OK;
}

void tsr__vec_free(tsr__vec *vec) {
  free(vec->v);
  *vec = (tsr__vec){0};
}
