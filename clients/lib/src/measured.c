/* What the table measured in a run, as CSV or HDF5 (trishake/measured.h). */
#include "trishake/measured.h"

#include "client_internal.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "trishake/client.h"

/* A block that waits for the commands of its samples: its arrays copied
 * into one allocation (the wire's are loaned). */
typedef struct pending {
  struct pending *next;
  uint64_t first_sample;
  uint32_t count;
  double *rho, *rhodot, *force, *tau_ff, *error, *pose, *accel, *late;
} pending;

struct tsc_measured {
  FILE *f;              /* CSV rows, NULL for HDF5 */
  struct tsc__h5 *h5;   /* HDF5 rows, NULL for CSV */
  tsc_output out;       /* the file, when opened by name (owned) */
  bool owns_out;
  double rate_hz;
  /* Commands of samples cmd_base .. cmd_base + cmd_n - 1 (rho, 3 each). */
  double *cmd;
  uint64_t cmd_base;
  size_t cmd_n, cmd_cap;
  uint64_t cmd_received; /* samples of commands received, from 0 */
  pending *head, *tail;
  uint32_t next_seq; /* the block_seq expected next */
  double err_sumsq[3];
  tsc_measured_stats st;
};

static void fail(char *err, size_t size, const char *what) { snprintf(err, size, "%s", what); }

static const char *write_failed(const tsc_measured *m) {
  return m->h5 ? "writing the measured HDF5 file failed" : "writing the measured CSV failed";
}

tsc_measured *tsc_measured_open(FILE *f, double rate_hz, char *err, size_t err_size) {
  tsc_measured *m = calloc(1, sizeof *m);
  if (!m) {
    fail(err, err_size, "out of memory");
    return NULL;
  }
  m->f = f;
  m->rate_hz = rate_hz;
  if (f && fputs(TSC_MEASURED_CSV_HEADER, f) == EOF) {
    fail(err, err_size, "writing the measured CSV failed");
    free(m);
    return NULL;
  }
  return m;
}

int tsc_measured_open_file(tsc_measured **out, const char *path, tsc_format format,
                           bool compress, const tsc_file_meta *meta, double rate_hz, char *err,
                           size_t err_size) {
  *out = NULL;
  tsc_output o;
  const int st = format == TSC_FORMAT_HDF5 ? tsc_output_open_file(&o, path, err, err_size)
                                           : tsc_output_open(&o, path, err, err_size);
  if (st != TSC_EXIT_OK) return st;
  tsc_measured *m = tsc_measured_open(o.f, rate_hz, err, err_size);
  if (!m) {
    tsc_output_discard(&o);
    return TSC_EXIT_ERROR;
  }
  m->out = o;
  m->owns_out = true;
  if (format == TSC_FORMAT_HDF5) {
    const tsc_file_meta none = {0};
    if (!(m->h5 = tsc__h5_create_measured(o.tmp_path, compress, meta ? meta : &none))) {
      const int e = errno;
      (void)snprintf(err, err_size, "%s: cannot create the HDF5 file%s%s", o.tmp_path,
                     e ? ": " : "", e ? strerror(e) : "");
      tsc_measured_free(m);
      return TSC_EXIT_ERROR;
    }
  }
  *out = m;
  return TSC_EXIT_OK;
}

const char *tsc_measured_name(const tsc_measured *m) {
  return m->owns_out ? tsc_output_name(&m->out) : "the stream";
}

/* Sample k's row into the HDF5 chunks: the same doubles as the CSV's. */
static int h5_row(tsc_measured *m, uint64_t k, const double *cmd, const double *rho,
                  const double *rhodot, const double *force, const double *tau_ff,
                  const double *error, const double *pose, const double *accel, double late) {
  struct tsc__h5 *h = m->h5;
  *tsc__h5_cell(h, TSC__H5_M_T) = (double)k / m->rate_hz;
  *tsc__h5_cell_u64(h, TSC__H5_M_SAMPLE) = k;
  double *c = tsc__h5_cell(h, TSC__H5_M_RHO_CMD);
  for (int j = 0; j < 3; j++) c[j] = cmd ? cmd[j] : rho[j] + error[j];
  memcpy(tsc__h5_cell(h, TSC__H5_M_RHO), rho, 3 * sizeof *rho);
  memcpy(tsc__h5_cell(h, TSC__H5_M_ERR), error, 3 * sizeof *error);
  memcpy(tsc__h5_cell(h, TSC__H5_M_FORCE), force, 3 * sizeof *force);
  memcpy(tsc__h5_cell(h, TSC__H5_M_TAU_FF), tau_ff, 3 * sizeof *tau_ff);
  memcpy(tsc__h5_cell(h, TSC__H5_M_RHODOT), rhodot, 3 * sizeof *rhodot);
  *tsc__h5_cell(h, TSC__H5_M_XDDOT) = accel[1];
  *tsc__h5_cell(h, TSC__H5_M_YDDOT) = accel[2];
  *tsc__h5_cell(h, TSC__H5_M_THETADDOT) = accel[0];
  *tsc__h5_cell(h, TSC__H5_M_X) = pose[1];
  *tsc__h5_cell(h, TSC__H5_M_Y) = pose[2];
  *tsc__h5_cell(h, TSC__H5_M_THETA) = pose[0];
  *tsc__h5_cell(h, TSC__H5_M_LATE) = late;
  return tsc__h5_row_done(h);
}

/* Sample k's row as CSV. */
static int csv_row(tsc_measured *m, uint64_t k, const double *cmd, const double *rho,
                   const double *rhodot, const double *force, const double *tau_ff,
                   const double *error, const double *pose, const double *accel, double late) {
  tsc_csv_row r;
  tsc_csv_row_begin(&r, m->f);
  tsc_csv_double(&r, (double)k / m->rate_hz);
  for (int j = 0; j < 3; j++) tsc_csv_double(&r, cmd ? cmd[j] : rho[j] + error[j]);
  const double *groups[4] = {rho, error, force, tau_ff};
  for (int g = 0; g < 4; g++)
    for (int j = 0; j < 3; j++) tsc_csv_double(&r, groups[g][j]);
  tsc_csv_double(&r, accel[1]);
  tsc_csv_double(&r, accel[2]);
  tsc_csv_double(&r, accel[0]);
  tsc_csv_uint(&r, k);
  for (int j = 0; j < 3; j++) tsc_csv_double(&r, rhodot[j]);
  tsc_csv_double(&r, pose[1]);
  tsc_csv_double(&r, pose[2]);
  tsc_csv_double(&r, pose[0]);
  tsc_csv_double(&r, late);
  return tsc_csv_row_end(&r);
}

/* Sample k's row; cmd NULL: rho_cmd = rho + err (no command of it came). */
static int write_row(tsc_measured *m, uint64_t k, const double *cmd, const double *rho,
                     const double *rhodot, const double *force, const double *tau_ff,
                     const double *error, const double *pose, const double *accel, double late) {
  if ((m->h5 ? h5_row : csv_row)(m, k, cmd, rho, rhodot, force, tau_ff, error, pose, accel,
                                 late) != 0)
    return -1;
  for (int j = 0; j < 3; j++) {
    m->err_sumsq[j] += error[j] * error[j];
    if (fabs(error[j]) > m->st.err_peak_m[j]) m->st.err_peak_m[j] = fabs(error[j]);
  }
  const double a = hypot(accel[1], accel[2]);
  if (a > m->st.accel_peak_mps2) m->st.accel_peak_mps2 = a;
  m->st.rows++;
  if (!cmd) m->st.from_error++;
  return 0;
}

/* Writes a pending block, each sample beside its command where that came.
 * The commands up to its end are then no longer needed. */
static int write_block(tsc_measured *m, const pending *p) {
  for (uint32_t i = 0; i < p->count; i++) {
    const uint64_t k = p->first_sample + i;
    const double *cmd = k >= m->cmd_base && k - m->cmd_base < m->cmd_n
                            ? &m->cmd[3 * (size_t)(k - m->cmd_base)]
                            : NULL;
    const size_t o = 3 * (size_t)i;
    if (write_row(m, k, cmd, p->rho + o, p->rhodot + o, p->force + o, p->tau_ff + o,
                  p->error + o, p->pose + o, p->accel + o, p->late[i]) != 0)
      return -1;
  }
  /* Drop the commands before the block's end (they can have no feedback
   * any more: blocks come in order). */
  const uint64_t end = p->first_sample + p->count;
  if (end > m->cmd_base) {
    const uint64_t drop = end - m->cmd_base < m->cmd_n ? end - m->cmd_base : m->cmd_n;
    memmove(m->cmd, m->cmd + 3 * drop, 3 * (m->cmd_n - (size_t)drop) * sizeof *m->cmd);
    m->cmd_n -= (size_t)drop;
    m->cmd_base += drop;
  }
  return 0;
}

/* Writes the pending blocks whose commands have all come, in order. */
static int flush(tsc_measured *m) {
  while (m->head && m->head->first_sample + m->head->count <= m->cmd_received) {
    pending *p = m->head;
    if (write_block(m, p) != 0) return -1;
    m->head = p->next;
    if (!m->head) m->tail = NULL;
    free(p);
  }
  return 0;
}

int tsc_measured_commands(tsc_measured *m, const tsk_sample *s, size_t n, char *err,
                          size_t err_size) {
  if (m->cmd_n + n > m->cmd_cap) {
    size_t cap = m->cmd_cap ? m->cmd_cap : 4096;
    while (cap < m->cmd_n + n) cap *= 2;
    double *c = realloc(m->cmd, 3 * cap * sizeof *c);
    if (!c) {
      fail(err, err_size, "out of memory");
      return -1;
    }
    m->cmd = c;
    m->cmd_cap = cap;
  }
  for (size_t i = 0; i < n; i++) memcpy(&m->cmd[3 * (m->cmd_n + i)], s[i].rho_m, 3 * sizeof(double));
  m->cmd_n += n;
  m->cmd_received += n;
  if (flush(m) != 0) {
    fail(err, err_size, write_failed(m));
    return -1;
  }
  return 0;
}

static pending *copy_block(const tsc_feedback_view *b) {
  const size_t n3 = 3 * (size_t)b->count;
  pending *p = malloc(sizeof *p + (7 * n3 + b->count) * sizeof(double));
  if (!p) return NULL;
  double *d = (double *)(p + 1);
  const double *src[7] = {b->rho_m, b->rhodot_mps, b->force_N, b->tau_ff_N,
                          b->error_m, b->pose, b->accel};
  double **dst[7] = {&p->rho, &p->rhodot, &p->force, &p->tau_ff, &p->error, &p->pose, &p->accel};
  for (int a = 0; a < 7; a++) {
    *dst[a] = d;
    if (n3) memcpy(d, src[a], n3 * sizeof *d);
    d += n3;
  }
  p->late = d;
  if (b->count) memcpy(d, b->late_us, b->count * sizeof *d);
  p->next = NULL;
  p->first_sample = b->first_sample;
  p->count = b->count;
  return p;
}

int tsc_measured_feedback(tsc_measured *m, const tsc_feedback_view *b, char *note,
                          size_t note_size) {
  const uint32_t n3 = 3 * b->count;
  if (b->n_rho != n3 || b->n_rhodot != n3 || b->n_force != n3 || b->n_tau_ff != n3 ||
      b->n_error != n3 || b->n_pose != n3 || b->n_accel != n3 || b->n_late != b->count) {
    snprintf(note, note_size,
             "feedback block %" PRIu32 " is malformed: %" PRIu32 " samples, but sequences of "
             "%" PRIu32 "/%" PRIu32 "/%" PRIu32 "/%" PRIu32 "/%" PRIu32 "/%" PRIu32 "/%" PRIu32
             "/%" PRIu32 " values",
             b->block_seq, b->count, b->n_rho, b->n_rhodot, b->n_force, b->n_tau_ff, b->n_error,
             b->n_pose, b->n_accel, b->n_late);
    return -1;
  }
  if (b->block_seq < m->next_seq || (m->st.next_sample > 0 && b->first_sample < m->st.next_sample)) {
    m->st.ignored_blocks++;
    snprintf(note, note_size,
             "feedback block %" PRIu32 " (samples %" PRIu64 "..) came again or out of order "
             "(block %" PRIu32 " expected): left out",
             b->block_seq, b->first_sample, m->next_seq);
    return 1;
  }
  int said = 0;
  if (b->block_seq > m->next_seq) {
    const uint64_t missing = b->first_sample - m->st.next_sample;
    m->st.gap_blocks += b->block_seq - m->next_seq;
    m->st.gap_samples += missing;
    snprintf(note, note_size,
             "feedback blocks %" PRIu32 "..%" PRIu32 " never came: samples %" PRIu64 "..%" PRIu64
             " (%" PRIu64 ") are not in the measured file",
             m->next_seq, b->block_seq - 1, m->st.next_sample, b->first_sample - 1, missing);
    said = 1;
  }
  m->next_seq = b->block_seq + 1;
  m->st.next_sample = b->first_sample + b->count;
  m->st.last_seen = m->st.last_seen || b->last;
  pending *p = copy_block(b);
  if (!p) {
    snprintf(note, note_size, "out of memory");
    return -1;
  }
  if (m->tail)
    m->tail->next = p;
  else
    m->head = p;
  m->tail = p;
  if (flush(m) != 0) {
    snprintf(note, note_size, "%s", write_failed(m));
    return -1;
  }
  return said;
}

int tsc_measured_finish(tsc_measured *m, tsc_measured_stats *st, char *err, size_t err_size) {
  int rc = 0;
  while (m->head) {
    pending *p = m->head;
    if (rc == 0 && write_block(m, p) != 0) {
      fail(err, err_size, write_failed(m));
      rc = -1;
    }
    m->head = p->next;
    free(p);
  }
  m->tail = NULL;
  if (rc == 0 && m->f && fflush(m->f) != 0) {
    fail(err, err_size, write_failed(m));
    rc = -1;
  }
  for (int j = 0; j < 3 && m->st.rows > 0; j++)
    m->st.err_rms_m[j] = sqrt(m->err_sumsq[j] / (double)m->st.rows);
  *st = m->st;
  return rc;
}

/* The stats as attributes of the HDF5 file, then its n_samples and
 * complete (the table's last block came, none missing). */
static int h5_complete(tsc_measured *m) {
  const tsc_measured_stats *s = &m->st;
  int rc = tsc__h5_attr_u64(m->h5, "gap_blocks", s->gap_blocks);
  rc |= tsc__h5_attr_u64(m->h5, "gap_samples", s->gap_samples);
  rc |= tsc__h5_attr_u64(m->h5, "from_error", s->from_error);
  rc |= tsc__h5_attr_u64(m->h5, "ignored_blocks", s->ignored_blocks);
  rc |= tsc__h5_attr_u64(m->h5, "last_seen", s->last_seen ? 1 : 0);
  rc |= tsc__h5_attr_doubles(m->h5, "err_rms_m", s->err_rms_m, 3);
  rc |= tsc__h5_attr_doubles(m->h5, "err_peak_m", s->err_peak_m, 3);
  rc |= tsc__h5_attr_doubles(m->h5, "accel_peak_mps2", &s->accel_peak_mps2, 1);
  rc |= tsc__h5_close(m->h5, NULL, s->last_seen && s->gap_blocks == 0);
  m->h5 = NULL;
  return rc ? -1 : 0;
}

int tsc_measured_commit(tsc_measured *m, char *err, size_t err_size) {
  if (!m->owns_out) return TSC_EXIT_OK;
  if (m->h5 && h5_complete(m) != 0) {
    const int e = errno;
    (void)snprintf(err, err_size, "%s: writing the HDF5 file failed%s%s", m->out.tmp_path,
                   e ? ": " : "", e ? strerror(e) : "");
    tsc_output_discard(&m->out);
    m->owns_out = false;
    return TSC_EXIT_ERROR;
  }
  m->owns_out = false;
  return tsc_output_commit(&m->out, err, err_size);
}

void tsc_measured_free(tsc_measured *m) {
  if (!m) return;
  if (m->h5) (void)tsc__h5_close(m->h5, NULL, false);
  if (m->owns_out) tsc_output_discard(&m->out);
  while (m->head) {
    pending *p = m->head;
    m->head = p->next;
    free(p);
  }
  free(m->cmd);
  free(m);
}
