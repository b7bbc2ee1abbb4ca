/* The output file appears under its name only when complete: written as
 * PATH.tmp, renamed by commit, removed by discard. */
#include "tsc_test.h"
#include "trishake/client.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

static int exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

typedef struct paths {
  char dir[256], file[300], tmp[310];
} paths;

static void make_paths(paths *p) {
  snprintf(p->dir, sizeof p->dir, "%s/tsc-out-XXXXXX",
           getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
  assert_non_null(mkdtemp(p->dir));
  snprintf(p->file, sizeof p->file, "%s/out.csv", p->dir);
  snprintf(p->tmp, sizeof p->tmp, "%s.tmp", p->file);
}

static void test_commit_renames(void **state) {
  (void)state;
  paths p;
  make_paths(&p);
  tsc_output o;
  char err[256];
  assert_int_equal(tsc_output_open(&o, p.file, err, sizeof err), TSC_EXIT_OK);
  assert_false(tsc_output_is_stdout(&o));
  assert_true(tsc_output_is_atomic(&o));
  assert_true(fputs("a,b\n", o.f) >= 0);
  assert_true(exists(p.tmp));
  assert_false(exists(p.file)); /* not under its name while being written */
  assert_int_equal(tsc_output_commit(&o, err, sizeof err), TSC_EXIT_OK);
  assert_false(exists(p.tmp));
  FILE *f = fopen(p.file, "r");
  assert_non_null(f);
  char line[16] = "";
  assert_non_null(fgets(line, sizeof line, f));
  fclose(f);
  assert_string_equal(line, "a,b\n");
  assert_int_equal(remove(p.file), 0);
  assert_int_equal(rmdir(p.dir), 0);
}

static void test_discard_removes(void **state) {
  (void)state;
  paths p;
  make_paths(&p);
  tsc_output o;
  char err[256];
  assert_int_equal(tsc_output_open(&o, p.file, err, sizeof err), TSC_EXIT_OK);
  assert_true(fputs("partial\n", o.f) >= 0);
  tsc_output_discard(&o);
  assert_false(exists(p.tmp));
  assert_false(exists(p.file));
  assert_int_equal(rmdir(p.dir), 0);
}

static void test_stdout_and_errors(void **state) {
  (void)state;
  tsc_output o;
  char err[256] = "";
  assert_int_equal(tsc_output_open(&o, "-", err, sizeof err), TSC_EXIT_OK);
  assert_true(tsc_output_is_stdout(&o));
  assert_ptr_equal(o.f, stdout);
  assert_int_equal(tsc_output_commit(&o, err, sizeof err), TSC_EXIT_OK);
  assert_int_equal(tsc_output_open(&o, NULL, err, sizeof err), TSC_EXIT_OK);
  assert_true(tsc_output_is_stdout(&o));
  tsc_output_discard(&o);

  assert_int_equal(tsc_output_open(&o, "/nonexistent-dir/out.csv", err, sizeof err),
                   TSC_EXIT_ERROR);
  assert_string_equal(err, "/nonexistent-dir/out.csv.tmp: No such file or directory");
}

/* A write error that shows only at the final flush (a full disk, a closed
 * pipe) makes commit fail: a truncated CSV is never reported as complete. */
static void test_commit_reports_late_write_error(void **state) {
  (void)state;
  tsc_output o;
  char err[256] = "";
  if (!exists("/dev/full")) skip();
  /* Stand-in for a full disk: point the (stdout-kind) stream at /dev/full. */
  assert_int_equal(tsc_output_open(&o, "-", err, sizeof err), TSC_EXIT_OK);
  FILE *full = fopen("/dev/full", "w");
  assert_non_null(full);
  o.f = full;
  assert_true(fputs("row\n", o.f) >= 0); /* buffered: no error yet */
  assert_int_equal(tsc_output_commit(&o, err, sizeof err), TSC_EXIT_ERROR);
  assert_non_null(strstr(err, "No space left on device"));
  fclose(full);
}

/* An existing FIFO is written directly: renaming FILE.tmp onto it would
 * replace it with a plain file (with /dev/null as --out, the device). */
static void test_fifo_written_directly(void **state) {
  (void)state;
  paths p;
  make_paths(&p);
  assert_int_equal(mkfifo(p.file, 0600), 0);
  int rd = open(p.file, O_RDONLY | O_NONBLOCK); /* a reader, so the writer's open won't block */
  assert_true(rd >= 0);
  tsc_output o;
  char err[256];
  assert_int_equal(tsc_output_open(&o, p.file, err, sizeof err), TSC_EXIT_OK);
  assert_false(tsc_output_is_atomic(&o));
  assert_false(tsc_output_is_stdout(&o));
  assert_string_equal(tsc_output_name(&o), p.file);
  assert_false(exists(p.tmp));
  assert_true(fputs("row\n", o.f) >= 0);
  assert_int_equal(tsc_output_commit(&o, err, sizeof err), TSC_EXIT_OK);
  char buf[8] = "";
  assert_int_equal(read(rd, buf, sizeof buf), 4);
  assert_memory_equal(buf, "row\n", 4);
  close(rd);
  struct stat st;
  assert_int_equal(lstat(p.file, &st), 0);
  assert_true(S_ISFIFO(st.st_mode)); /* still the FIFO */
  assert_false(exists(p.tmp));
  assert_int_equal(remove(p.file), 0);
  assert_int_equal(rmdir(p.dir), 0);
}

/* A symlink stays a symlink; the file it points to gets the data. */
static void test_symlink_written_through(void **state) {
  (void)state;
  paths p;
  make_paths(&p);
  char target[320];
  snprintf(target, sizeof target, "%s/target.csv", p.dir);
  FILE *t = fopen(target, "w");
  assert_non_null(t);
  fclose(t);
  assert_int_equal(symlink(target, p.file), 0);
  tsc_output o;
  char err[256];
  assert_int_equal(tsc_output_open(&o, p.file, err, sizeof err), TSC_EXIT_OK);
  assert_true(fputs("a,b\n", o.f) >= 0);
  assert_int_equal(tsc_output_commit(&o, err, sizeof err), TSC_EXIT_OK);
  struct stat st;
  assert_int_equal(lstat(p.file, &st), 0);
  assert_true(S_ISLNK(st.st_mode));
  assert_int_equal(stat(target, &st), 0);
  assert_int_equal(st.st_size, 4);
  assert_int_equal(remove(p.file), 0);
  assert_int_equal(remove(target), 0);
  assert_int_equal(rmdir(p.dir), 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_commit_renames),
      cmocka_unit_test(test_discard_removes),
      cmocka_unit_test(test_stdout_and_errors),
      cmocka_unit_test(test_commit_reports_late_write_error),
      cmocka_unit_test(test_fifo_written_directly),
      cmocka_unit_test(test_symlink_written_through),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
