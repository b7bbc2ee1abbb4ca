/* End-to-end driver for the trishake binary (see cli_run.h). */
#define _POSIX_C_SOURCE 200809L

#include "cli_run.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdarg.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

extern char **environ;

char *cli_tmpdir(void) {
  const char *base = getenv("TMPDIR");
  char tmpl[512];
  snprintf(tmpl, sizeof tmpl, "%s/tsc-test-XXXXXX", base && *base ? base : "/tmp");
  char *dir = mkdtemp(tmpl);
  assert_non_null(dir);
  char *copy = strdup(dir);
  assert_non_null(copy);
  return copy;
}

char *cli_path(const char *dir, const char *name) {
  size_t n = strlen(dir) + strlen(name) + 2;
  char *p = malloc(n);
  assert_non_null(p);
  snprintf(p, n, "%s/%s", dir, name);
  return p;
}

char *cli_read_file(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc(cap + 1);
  assert_non_null(buf);
  size_t got;
  while ((got = fread(buf + n, 1, cap - n, f)) > 0) {
    n += got;
    if (n == cap) {
      cap *= 2;
      buf = realloc(buf, cap + 1);
      assert_non_null(buf);
    }
  }
  assert_int_equal(ferror(f), 0);
  fclose(f);
  buf[n] = '\0';
  if (len) *len = n;
  return buf;
}

void cli_write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  assert_true(fputs(text, f) >= 0);
  assert_int_equal(fclose(f), 0);
}

int cli_exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

void cli_run(const char *const args[], cli_result *r) {
  memset(r, 0, sizeof *r);
  char *dir = cli_tmpdir();
  char *out_path = cli_path(dir, "stdout"), *err_path = cli_path(dir, "stderr");

  const char *argv[64];
  size_t n = 0;
  argv[n++] = TRISHAKE_BIN;
  for (size_t i = 0; args[i]; i++) {
    assert_true(n < sizeof argv / sizeof argv[0] - 1);
    argv[n++] = args[i];
  }
  argv[n] = NULL;

  posix_spawn_file_actions_t fa;
  assert_int_equal(posix_spawn_file_actions_init(&fa), 0);
  assert_int_equal(
      posix_spawn_file_actions_addopen(&fa, 1, out_path, O_WRONLY | O_CREAT | O_TRUNC, 0600), 0);
  assert_int_equal(
      posix_spawn_file_actions_addopen(&fa, 2, err_path, O_WRONLY | O_CREAT | O_TRUNC, 0600), 0);
  pid_t pid;
  int rc = posix_spawn(&pid, TRISHAKE_BIN, &fa, NULL, (char *const *)argv, environ);
  assert_int_equal(rc, 0);
  posix_spawn_file_actions_destroy(&fa);
  int wst;
  pid_t w;
  while ((w = waitpid(pid, &wst, 0)) < 0 && errno == EINTR) {
  }
  assert_int_equal(w, pid);
  r->status = WIFEXITED(wst) ? WEXITSTATUS(wst) : -1;
  r->out = cli_read_file(out_path, &r->out_len);
  r->err = cli_read_file(err_path, &r->err_len);
  assert_non_null(r->out);
  assert_non_null(r->err);
  assert_int_equal(remove(out_path), 0);
  assert_int_equal(remove(err_path), 0);
  assert_int_equal(rmdir(dir), 0);
  free(out_path);
  free(err_path);
  free(dir);
}

void cli_result_free(cli_result *r) {
  free(r->out);
  free(r->err);
  r->out = r->err = NULL;
}

void cli_assert_one_line(const char *err, const char *prefix, const char *part) {
  size_t len = strlen(err);
  const char *nl = strchr(err, '\n');
  if (strncmp(err, prefix, strlen(prefix)) != 0 || !strstr(err, part) || !nl ||
      nl != err + len - 1) {
    print_error("stderr: \"%s\"\nwanted one line starting \"%s\" containing \"%s\"\n", err, prefix,
                part);
    fail();
  }
}

size_t cli_parse_csv(const char *text, const char *header, size_t ncols, double **values) {
  size_t hlen = strlen(header);
  if (strncmp(text, header, hlen) != 0) {
    print_error("CSV header: \"%.*s\"\n", (int)strcspn(text, "\n"), text);
    fail();
  }
  const char *p = text + hlen;
  size_t cap = 1024, rows = 0;
  double *v = malloc(cap * ncols * sizeof *v);
  assert_non_null(v);
  while (*p) {
    if (rows == cap) {
      cap *= 2;
      v = realloc(v, cap * ncols * sizeof *v);
      assert_non_null(v);
    }
    for (size_t c = 0; c < ncols; c++) {
      char *end;
      double x = strtod(p, &end);
      if (end == p || !isfinite(x) || *end != (c + 1 < ncols ? ',' : '\n')) {
        print_error("CSV row %zu, column %zu: \"%.*s\"\n", rows + 1, c + 1, (int)strcspn(p, "\n"),
                    p);
        fail();
      }
      v[rows * ncols + c] = x;
      p = end + 1;
    }
    rows++;
  }
  *values = v;
  return rows;
}
