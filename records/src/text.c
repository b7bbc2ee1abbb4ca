/* Small string helpers and the checked number parser. */
#include "internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int tsr__parse_double(const char *tok, double *out) {
  if (!tok[0] || isspace((unsigned char)tok[0])) return -1;
  char *end = NULL;
  errno = 0;
  const double v = strtod(tok, &end);
  if (end == tok || *end != '\0') return -1;
  /* ERANGE on underflow is a value that rounds to (nearly) zero: accept it */
  if ((errno == ERANGE && fabs(v) > 1.0) || !isfinite(v)) return -2;
  *out = v;
  return 0;
}

char *tsr__trim(char *s) {
  while (isspace((unsigned char)*s)) s++;
  size_t n = strlen(s);
  while (n > 0 && isspace((unsigned char)s[n - 1])) s[--n] = '\0';
  return s;
}

int tsr__blank(const char *s) {
  for (; *s; s++)
    if (!isspace((unsigned char)*s)) return 0;
  return 1;
}

int tsr__contains_ci(const char *hay, const char *needle) {
  const size_t n = strlen(needle);
  for (; *hay; hay++) {
    size_t i = 0;
    while (i < n && hay[i] && tolower((unsigned char)hay[i]) == tolower((unsigned char)needle[i]))
      i++;
    if (i == n) return 1;
  }
  return n == 0;
}

void tsr__copy_str(char *dst, size_t size, const char *src) {
  if (size == 0) return;
  snprintf(dst, size, "%s", src ? src : "");
}

const char *tsr__basename(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}
