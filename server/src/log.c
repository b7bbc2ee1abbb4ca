#include "log.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

static const char *const level_names[] = {"error", "warn", "info", "debug"};
/* syslog priorities (sd-daemon.h SD_ERR .. SD_DEBUG) the journal reads. */
static const int level_priority[] = {3, 4, 6, 7};

int tsd_log_parse_level(const char *name) {
  for (int i = 0; i <= TSD_DEBUG; i++)
    if (strcmp(name, level_names[i]) == 0)
      return i;
  return -1;
}

bool tsd_log_stderr_is_journal(void) {
  const char *js = getenv("JOURNAL_STREAM");
  unsigned long long dev = 0, ino = 0;
  struct stat st;
  if (!js || sscanf(js, "%llu:%llu", &dev, &ino) != 2 || fstat(2, &st) != 0)
    return false;
  return (unsigned long long)st.st_dev == dev && (unsigned long long)st.st_ino == ino;
}

void tsd_logf(const tsd_log *log, tsd_level level, const char *fmt, ...) {
  if (level > log->level)
    return;
  /* The line's prefix: the journal's priority, or the time. */
  char prefix[80];
  if (log->journal) {
    snprintf(prefix, sizeof prefix, "<%d>", level_priority[level]);
  } else {
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    struct tm tm;
    gmtime_r(&ts.tv_sec, &tm);
    char stamp[40];
    strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
    snprintf(prefix, sizeof prefix, "%s.%06ldZ ", stamp, ts.tv_nsec / 1000L);
  }
  char line[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  /* One fprintf per line: stdio locks the stream, so lines of different
   * threads never interleave. */
  fprintf(stderr, "%s%-5s trishaked: %s\n", prefix, level_names[level], line);
}
