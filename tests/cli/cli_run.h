/* End-to-end test driver: runs build/bin/trishake with posix_spawn and
 * captures its exit status, stdout and stderr. */
#ifndef TSC_CLI_RUN_H
#define TSC_CLI_RUN_H

#include <stddef.h>

typedef struct cli_result {
  int status; /* exit status, or -1 if killed by a signal */
  char *out;  /* stdout, NUL-terminated (malloc'd) */
  size_t out_len;
  char *err; /* stderr, NUL-terminated (malloc'd) */
  size_t err_len;
} cli_result;

/* Runs `trishake args...` (args NULL-terminated) in the test's working
 * directory; fails the test if it cannot be run at all. */
void cli_run(const char *const args[], cli_result *r);
void cli_result_free(cli_result *r);

/* A fresh temporary directory (malloc'd path); the test removes what it
 * made in it. */
char *cli_tmpdir(void);
/* dir/name, malloc'd */
char *cli_path(const char *dir, const char *name);
/* Reads a whole file (malloc'd, NUL-terminated); NULL if it does not exist. */
char *cli_read_file(const char *path, size_t *len);
/* Writes text to path. */
void cli_write_file(const char *path, const char *text);
/* True if path exists. */
int cli_exists(const char *path);

/* Asserts that `err` is exactly one line starting with `prefix` and
 * containing `part`. */
void cli_assert_one_line(const char *err, const char *prefix, const char *part);

/* Parses the CSV `text`: checks the header is `header`, every row has
 * `ncols` finite numbers; returns the row count and a malloc'd row-major
 * array of values in *values. */
size_t cli_parse_csv(const char *text, const char *header, size_t ncols, double **values);

#endif
