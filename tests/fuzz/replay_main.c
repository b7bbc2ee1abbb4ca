/*
 * The plain driver of every fuzz harness: replays files through
 * LLVMFuzzerTestOneInput without libFuzzer, so that the seed corpus and every
 * input under regressions/ run as ordinary CTest tests in any build (gcc or
 * clang, with or without the sanitizers).
 *
 *   fuzz_<name>_replay PATH...
 *
 * Each PATH is a file, or a directory whose regular files (not recursively,
 * skipping names that start with '.') are replayed in name order. A missing
 * directory is skipped (regressions/<name>/ may not exist yet); a missing
 * file is an error. A harness that finds a violation aborts, so a failure
 * is a crash of this program, named by the last "replay:" line printed.
 */
#define _XOPEN_SOURCE 700 /* realpath */

#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

static int replay_file(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) {
    fprintf(stderr, "replay: %s: %s\n", path, strerror(errno));
    return -1;
  }
  size_t cap = 4096, len = 0;
  uint8_t *buf = malloc(cap);
  for (;;) {
    if (!buf) {
      fprintf(stderr, "replay: %s: out of memory\n", path);
      fclose(f);
      return -1;
    }
    len += fread(buf + len, 1, cap - len, f);
    if (len < cap) break;
    uint8_t *bigger = realloc(buf, cap * 2);
    if (!bigger) free(buf);
    buf = bigger;
    cap *= 2;
  }
  int bad = ferror(f);
  fclose(f);
  if (bad) {
    fprintf(stderr, "replay: %s: read error\n", path);
    free(buf);
    return -1;
  }
  printf("replay: %s (%zu bytes)\n", path, len);
  fflush(stdout);
  /* An exact-size copy, so that ASan sees a read one past the input. */
  uint8_t *exact = malloc(len ? len : 1);
  if (!exact) {
    free(buf);
    return -1;
  }
  if (len) memcpy(exact, buf, len);
  free(buf);
  (void)LLVMFuzzerTestOneInput(exact, len);
  free(exact);
  return 0;
}

static int cmp_names(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

static int replay_dir(const char *dir, int *count) {
  DIR *d = opendir(dir);
  if (!d) {
    fprintf(stderr, "replay: %s: %s\n", dir, strerror(errno));
    return -1;
  }
  char **names = NULL;
  size_t n = 0, cap = 0;
  int rc = 0;
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    if (e->d_name[0] == '.') continue;
    if (n == cap) {
      size_t nc = cap ? cap * 2 : 64;
      char **bigger = realloc(names, nc * sizeof *bigger);
      if (!bigger) {
        rc = -1;
        break;
      }
      names = bigger;
      cap = nc;
    }
    size_t need = strlen(dir) + strlen(e->d_name) + 2;
    names[n] = malloc(need);
    if (!names[n]) {
      rc = -1;
      break;
    }
    snprintf(names[n], need, "%s/%s", dir, e->d_name);
    n++;
  }
  closedir(d);
  if (n) qsort(names, n, sizeof *names, cmp_names);
  for (size_t i = 0; i < n; i++) {
    struct stat st;
    if (rc == 0 && stat(names[i], &st) == 0 && S_ISREG(st.st_mode)) {
      if (replay_file(names[i]) < 0) rc = -1;
      else (*count)++;
    }
    free(names[i]);
  }
  free(names);
  return rc;
}

/* PATH as an absolute name (a harness's initialiser may change directory:
 * fuzz_config does), keeping a trailing '/'; PATH itself if it does not
 * resolve. malloc'd. */
static char *absolute(const char *path) {
  char *abs = realpath(path, NULL);
  const char *base = abs ? abs : path;
  const size_t n = strlen(path);
  const int slash = n > 0 && path[n - 1] == '/' && abs;
  char *out = malloc(strlen(base) + 2);
  if (out) snprintf(out, strlen(base) + 2, "%s%s", base, slash ? "/" : "");
  free(abs);
  return out;
}

int main(int argc, char **argv) {
  char **paths = calloc((size_t)argc + 1, sizeof *paths);
  if (!paths) return 1;
  for (int i = 1; i < argc; i++)
    if (!(paths[i] = absolute(argv[i]))) return 1;
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  int count = 0, rc = 0;
  for (int i = 1; i < argc; i++) {
    const char *path = paths[i];
    struct stat st;
    if (stat(path, &st) != 0) {
      if (errno == ENOENT && path[0] && path[strlen(path) - 1] == '/') continue;
      fprintf(stderr, "replay: %s: %s\n", path, strerror(errno));
      rc = 1;
    } else if (S_ISDIR(st.st_mode)) {
      if (replay_dir(path, &count) < 0) rc = 1;
    } else if (replay_file(path) < 0) {
      rc = 1;
    } else {
      count++;
    }
  }
  for (int i = 1; i < argc; i++) free(paths[i]);
  free(paths);
  printf("replay: %d input(s) done%s\n", count, rc ? ", with errors" : "");
  return rc;
}
