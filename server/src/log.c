#include "log.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

static const char *const level_names[] = {"error", "warn", "info", "debug"};

int tsd_log_parse_level(const char *name) {
  for (int i = 0; i <= TSD_DEBUG; i++)
    if (strcmp(name, level_names[i]) == 0)
      return i;
  return -1;
}

void tsd_logf(const tsd_log *log, tsd_level level, const char *fmt, ...) {
  if (level > log->level)
    return;
  struct timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  struct tm tm;
  gmtime_r(&ts.tv_sec, &tm);
  char stamp[32];
  strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
  char line[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  /* One fprintf per line: stdio locks the stream, so lines of different
   * threads never interleave. */
  fprintf(stderr, "%s.%06ldZ %-5s trishaked: %s\n", stamp, ts.tv_nsec / 1000L,
          level_names[level], line);
}
