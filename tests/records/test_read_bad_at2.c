/* The AT2 reader on each kind of malformed file, made at test time from the
 * shared record: an error code, "FILE:LINE: what", and no record. */
#include <math.h>
#include <time.h>

#include "rec_test.h"

static char *elc; /* the shared record's text */
static size_t elc_len;

static int setup(void **state) {
  rt_group_setup(state);
  elc = rt_slurp(ELC_PATH, &elc_len);
  return 0;
}

static int teardown(void **state) {
  free(elc);
  return rt_group_teardown(state);
}

/* The shared text with line `line` replaced by `repl` (NULL: cut the file
 * `cut` bytes into that line instead), written as dir/I-ELC180.AT2. */
static const char *variant(int line, const char *repl, size_t cut, char *path, size_t size) {
  char *start = rt_line(elc, line);
  assert_non_null(start);
  char *end = strchr(start, '\n');
  end = end ? end + 1 : elc + elc_len;
  const size_t head = (size_t)(start - elc);
  char *text = malloc(elc_len + strlen(repl ? repl : "") + 2);
  assert_non_null(text);
  memcpy(text, elc, head);
  size_t len = head;
  if (repl) {
    len += (size_t)sprintf(text + len, "%s\n", repl);
    memcpy(text + len, end, (size_t)(elc + elc_len - end));
    len += (size_t)(elc + elc_len - end);
  } else {
    memcpy(text + len, start, cut);
    len += cut;
  }
  rt_write(rt_file(rt_tmp(), "I-ELC180.AT2", path, size), text, len);
  free(text);
  return path;
}

/* Reads path and expects err with a message ending in `suffix`. */
static void expect_error(const char *path, int err, const char *suffix) {
  tsr_record *rec = (tsr_record *)&rec; /* must come back NULL */
  tsk_diag diag = {{0}};
  assert_int_equal(tsr_read_at2(path, TSK_AXIS_X, &rec, &diag), err);
  assert_null(rec);
  assert_ends_with(diag.msg, suffix);
  char prefix[160];
  snprintf(prefix, sizeof prefix, "%s:", path);
  assert_true(strncmp(diag.msg, prefix, strlen(prefix)) == 0);
}

/* One line of the shared record replaced, and the error it must give. */
typedef struct bad_line {
  int line;
  const char *repl;
  int err;
  const char *suffix;
} bad_line;

static void expect_lines(const bad_line *cases, size_t n) {
  char path[128];
  for (size_t i = 0; i < n; i++) {
    variant(cases[i].line, cases[i].repl, 0, path, sizeof path);
    expect_error(path, cases[i].err, cases[i].suffix);
  }
}

#define EXPECT_LINES(cases) expect_lines(cases, sizeof cases / sizeof cases[0])

static void not_a_number(void **state) {
  (void)state;
  static const bad_line cases[] = {
      {7, "   0.6x3E-02   0.620031E-02   0.627939E-02   0.630546E-02   0.627553E-02", TSR_EFORMAT,
       "I-ELC180.AT2:7: not a number: \"0.6x3E-02\""},
      {9, "   0.6E-02 nan", TSR_EFORMAT, ":9: not a finite number: \"nan\""},
      {9, "   0.6E-02 1e999", TSR_EFORMAT, ":9: not a finite number: \"1e999\""},
      {10, "   0.6E-02, 0.7E-02", TSR_EFORMAT, ":10: not a number: \"0.6E-02,\""},
  };
  EXPECT_LINES(cases);
}

static void truncated(void **state) {
  (void)state;
  char path[128];
  variant(500, NULL, 17, path, sizeof path); /* line 500 cut after its first value */
  expect_error(path, TSR_EFORMAT, ":500: truncated: 2476 values, NPTS = 4000 (line 4)");
}

static void npts_disagrees(void **state) {
  (void)state;
  static const bad_line cases[] = {
      {4, "4001    0.0100    NPTS, DT", TSR_EFORMAT,
       ":804: truncated: 4000 values, NPTS = 4001 (line 4)"},
      {4, "3999    0.0100    NPTS, DT", TSR_EFORMAT, ":804: more values than NPTS = 3999 (line 4)"},
      {4, "NPTS=  4000.5, DT= .01 SEC", TSR_EFORMAT, ":4: NPTS is not a whole number: \"4000.5\""},
      {4, "1    0.0100    NPTS, DT", TSR_EFORMAT, ":4: NPTS = 1, need at least 2"},
  };
  EXPECT_LINES(cases);
}

static void dt_not_positive(void **state) {
  (void)state;
  static const bad_line cases[] = {
      {4, "4000    0.0000    NPTS, DT", TSR_EFORMAT, ":4: DT = 0 s, must be > 0"},
      {4, "NPTS=  4000, DT=  -.0100 SEC", TSR_EFORMAT, ":4: DT = -0.01 s, must be > 0"},
      {4, "NPTS=  4000, DT=  abc SEC", TSR_EFORMAT, ":4: DT is not a number: \"abc\""},
  };
  EXPECT_LINES(cases);
}

/* A claimed NPTS of 10^12 is refused before anything is allocated: fast,
 * and under ASan an 8 TB allocation would abort the test. */
static void huge_npts_not_allocated(void **state) {
  (void)state;
  static const bad_line cases[] = {
      {4, "1000000000000    0.0100    NPTS, DT", TSR_ERANGE,
       ":4: NPTS = 1e+12 exceeds the limit of 100000000 samples"},
      {4, "NPTS= 99999999, DT= .01 SEC", TSR_EFORMAT, /* allowed, but the data stop */
       ":804: truncated: 4000 values, NPTS = 99999999 (line 4)"},
  };
  const clock_t t0 = clock();
  EXPECT_LINES(cases);
  assert_true((double)(clock() - t0) / CLOCKS_PER_SEC < 2.0);
}

static void empty_and_missing_header(void **state) {
  (void)state;
  char path[128];
  rt_write_str(rt_file(rt_tmp(), "empty.AT2", path, sizeof path), "");
  expect_error(path, TSR_EFORMAT, "empty.AT2:1: empty file: header line 1 of 4 (title) missing");
  rt_write_str(path, "PEER NGA STRONG MOTION DATABASE RECORD\nIMPERIAL VALLEY\n");
  expect_error(path, TSR_EFORMAT, ":2: truncated header: header line 3 of 4 (units) missing");
  rt_write_str(path, "PEER\nIMPERIAL\nACCELERATION TIME HISTORY IN UNITS OF G\n");
  expect_error(path, TSR_EFORMAT, ":3: truncated header: header line 4 of 4 (NPTS, DT) missing");
  rt_write_str(path,
               "PEER\nIMPERIAL\nACCELERATION TIME HISTORY IN UNITS OF G\n4000 0.01 NPTS, DT\n");
  expect_error(path, TSR_EFORMAT, ":4: truncated: 0 values, NPTS = 4000 (line 4)");
}

static void header_lines_malformed(void **state) {
  (void)state;
  static const bad_line cases[] = {
      {3, "VELOCITY TIME HISTORY IN UNITS OF CM/SEC", TSR_EFORMAT,
       ":3: units line must say \"ACCELERATION ... IN UNITS OF G\" or \"DISPLACEMENT ... "
       "IN UNITS OF CM\", got \"VELOCITY TIME HISTORY IN UNITS OF CM/SEC\""},
      /* a data line where the NPTS, DT line should be (a header line missing) */
      {4, "  -0.640318E-02  -0.602871E-02   0.530416E-03   0.774326E-02   0.689038E-02",
       TSR_EFORMAT,
       ":4: expected \"NPTS, DT\" as \"4000 0.0100 NPTS, DT\" or \"NPTS= 4000, DT= .0100 "
       "SEC\", got \"  -0.640318E-02  -0.602871E-02   0.530416E-03   0.774326E-02\""},
      {4, "NPTS= 4000, DT= .01 SEC, FILTERED", TSR_EFORMAT,
       ":4: NPTS, DT line: unexpected \"FILTERED\""},
  };
  EXPECT_LINES(cases);
}

static void binary_and_long_lines(void **state) {
  (void)state;
  char path[128];
  char *start = rt_line(elc, 6);
  const size_t at = (size_t)(start - elc) + 3;
  elc[at] = '\0';
  rt_write(rt_file(rt_tmp(), "nul.AT2", path, sizeof path), elc, elc_len);
  elc[at] = '0';
  expect_error(path, TSR_EFORMAT, "nul.AT2:6: NUL byte in a text file");
  char *longline = malloc(5001);
  assert_non_null(longline);
  memset(longline, '1', 5000);
  longline[5000] = '\0';
  variant(8, longline, 0, path, sizeof path);
  free(longline);
  expect_error(path, TSR_EFORMAT, ":8: line longer than 4096 characters");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(not_a_number),
      cmocka_unit_test(truncated),
      cmocka_unit_test(npts_disagrees),
      cmocka_unit_test(dt_not_positive),
      cmocka_unit_test(huge_npts_not_allocated),
      cmocka_unit_test(empty_and_missing_header),
      cmocka_unit_test(header_lines_malformed),
      cmocka_unit_test(binary_and_long_lines),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
