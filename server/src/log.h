/* Levelled, timestamped log lines on stderr. The logger is an object the
 * server passes around (no global state). */
#ifndef TSD_LOG_H
#define TSD_LOG_H

typedef enum tsd_level { TSD_ERROR = 0, TSD_WARN, TSD_INFO, TSD_DEBUG } tsd_level;

typedef struct tsd_log {
  tsd_level level;
} tsd_log;

/* "error", "warn", "info", "debug" -> level; returns -1 for anything else. */
int tsd_log_parse_level(const char *name);

void tsd_logf(const tsd_log *log, tsd_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
