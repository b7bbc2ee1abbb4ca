/* Levelled log lines on stderr: UTC timestamps on a terminal or in a file;
 * under systemd (stderr is the journal, JOURNAL_STREAM) a syslog priority
 * prefix instead, the journal keeping the time. The logger is an object the
 * server passes around (no global state). */
#ifndef TSD_LOG_H
#define TSD_LOG_H

#include <stdbool.h>

typedef enum tsd_level { TSD_ERROR = 0, TSD_WARN, TSD_INFO, TSD_DEBUG } tsd_level;

typedef struct tsd_log {
  tsd_level level;
  bool journal; /* stderr is the systemd journal: "<N>" prefix, no timestamp */
} tsd_log;

/* "error", "warn", "info", "debug" -> level; returns -1 for anything else. */
int tsd_log_parse_level(const char *name);

/* True when stderr is the journal stream systemd names in JOURNAL_STREAM
 * ("DEV:INODE" of the stream it connected), not merely inherited. */
bool tsd_log_stderr_is_journal(void);

void tsd_logf(const tsd_log *log, tsd_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
