/* The CSV writer of every trishake table: sample rows (predict, submit,
 * replay, both vendors' clients) and the RFC 4180 fields of other tables
 * (monitor --csv). One writer, so that predict's and submit's files are the
 * same to the byte. */
#include "client_internal.h"

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int tsc_csv_write_header(FILE *f) { return fputs(TSC_CSV_HEADER, f) < 0 ? -1 : 0; }

int tsc__csv_write_blocks(FILE *f, const tsk_sample *s, size_t n, char *buf, size_t cap_rows) {
  for (size_t i = 0; i < n; i += cap_rows) {
    const size_t len = tsc__csv_rows(s + i, n - i < cap_rows ? n - i : cap_rows, buf);
    if (fwrite(buf, 1, len, f) != len) return -1;
  }
  return 0;
}

int tsc_csv_write_samples(FILE *f, const tsk_sample *s, size_t n) {
  /* Up to 1024 rows (about 330 kB) formatted into one buffer and given to
   * stdio in one fwrite: larger than the stream's buffer, so stdio writes
   * most of it straight to the file instead of copying it first. */
  enum { ROWS = 1024 };
  const size_t cap = n < ROWS ? n : ROWS;
  char *block = malloc(cap * TSC__CSV_ROW_MAX + 1);
  if (!block) return -1; /* errno ENOMEM */
  const int rc = tsc__csv_write_blocks(f, s, n, block, cap);
  free(block);
  return rc;
}

void tsc_csv_row_begin(tsc_csv_row *r, FILE *f) {
  r->f = f;
  r->n_fields = 0;
  r->failed = false;
}

/* The separator before every field but the first. */
static void tsc__sep(tsc_csv_row *r) {
  if (r->n_fields++ > 0 && putc(',', r->f) == EOF) r->failed = true;
}

void tsc_csv_text(tsc_csv_row *r, const char *s) {
  tsc__sep(r);
  if (!s[strcspn(s, ",\"\r\n")]) {
    if (fputs(s, r->f) < 0) r->failed = true;
    return;
  }
  /* RFC 4180 2.6-2.7: enclosed in quotes, a quote doubled. */
  if (putc('"', r->f) == EOF) r->failed = true;
  for (const char *p = s; *p; p++)
    if ((*p == '"' && putc('"', r->f) == EOF) || putc(*p, r->f) == EOF) r->failed = true;
  if (putc('"', r->f) == EOF) r->failed = true;
}

void tsc_csv_double(tsc_csv_row *r, double v) {
  char buf[TSC__SHORTEST_MAX];
  const size_t n = tsc__shortest(v, buf);
  tsc__sep(r);
  if (fwrite(buf, 1, n, r->f) != n) r->failed = true;
}

void tsc_csv_uint(tsc_csv_row *r, uint64_t v) {
  tsc__sep(r);
  if (fprintf(r->f, "%" PRIu64, v) < 0) r->failed = true;
}

void tsc_csv_empty(tsc_csv_row *r, unsigned n) {
  for (unsigned i = 0; i < n; i++) tsc__sep(r);
}

int tsc_csv_row_end(tsc_csv_row *r) {
  if (putc('\n', r->f) == EOF) r->failed = true;
  return r->failed ? -1 : 0;
}
