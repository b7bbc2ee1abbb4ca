/* Samples, or what a table measured, as HDF5 (libhdf5): one extendible,
 * chunked dataset per quantity with its unit as an attribute, the run's
 * description as attributes of the file. Rows are gathered into one chunk per dataset and written when it is
 * full, so memory stays at one chunk whatever the length. */
#include "client_internal.h"

#include <hdf5.h>
#include <stdlib.h>
#include <string.h>

/* Rows per chunk: 4096 x 3 doubles = 96 kB, well inside HDF5's 1 MB chunk
 * cache, and few enough writes (one per dataset a chunk) to stream at memory
 * speed. */
enum { TSC__H5_CHUNK = 4096, TSC__H5_MAX_DS = 15 };

/* A dataset: its CSV name, so that a column is found by the same name in
 * either format; the vectors are [n, 3] by actuator. */
typedef struct {
  const char *name, *units, *columns;
  int width;
  bool u64; /* uint64 in the file and in memory, else double */
} tsc__h5_col;

typedef struct {
  const char *format; /* the file's "format" attribute */
  int n_ds;
  const tsc__h5_col *ds;
} tsc__h5_layout;

static const tsc__h5_col tsc__h5_samples_ds[] = {
    {"t_s", "s", NULL, 1, false},
    {"x_m", "m", NULL, 1, false},
    {"y_m", "m", NULL, 1, false},
    {"theta_rad", "rad", NULL, 1, false},
    {"rho_m", "m", "actuator 1, 2, 3 (from mid-stroke)", 3, false},
    {"rhodot_mps", "m/s", "actuator 1, 2, 3", 3, false},
    {"rhoddot_mps2", "m/s^2", "actuator 1, 2, 3", 3, false},
    {"tau_N", "N", "actuator 1, 2, 3", 3, false},
};

/* In the order of enum tsc__h5_measured_ds. */
static const tsc__h5_col tsc__h5_measured_ds[] = {
    {"t_s", "s", NULL, 1, false},
    {"sample", "1", NULL, 1, true},
    {"rho_cmd_m", "m", "actuator 1, 2, 3 (from mid-stroke)", 3, false},
    {"rho_m", "m", "actuator 1, 2, 3 (from mid-stroke)", 3, false},
    {"err_m", "m", "actuator 1, 2, 3", 3, false},
    {"force_N", "N", "actuator 1, 2, 3", 3, false},
    {"tau_ff_N", "N", "actuator 1, 2, 3", 3, false},
    {"rhodot_mps", "m/s", "actuator 1, 2, 3", 3, false},
    {"xddot_mps2", "m/s^2", NULL, 1, false},
    {"yddot_mps2", "m/s^2", NULL, 1, false},
    {"thetaddot_radps2", "rad/s^2", NULL, 1, false},
    {"x_m", "m", NULL, 1, false},
    {"y_m", "m", NULL, 1, false},
    {"theta_rad", "rad", NULL, 1, false},
    {"late_us", "us", NULL, 1, false},
};

static const tsc__h5_layout tsc__h5_samples = {
    "trishake samples 1: one dataset per quantity, SI", 8, tsc__h5_samples_ds};
static const tsc__h5_layout tsc__h5_measured = {
    "trishake measured 1: what the table measured, one dataset per quantity, SI",
    TSC__H5_M_COUNT, tsc__h5_measured_ds};

struct tsc__h5 {
  const tsc__h5_layout *lay;
  hid_t file, ds[TSC__H5_MAX_DS];
  void *col[TSC__H5_MAX_DS]; /* one chunk of rows each: width x 8 bytes a row */
  size_t n_buf;              /* rows in col */
  uint64_t n_written;        /* rows in the file */
  bool failed;
};

/* A UTF-8 string attribute of `obj` (variable length: h5py gives a str,
 * MATLAB's h5readatt a char array). */
static int tsc__h5_text(hid_t obj, const char *name, const char *value) {
  if (!value) return 0;
  hid_t t = H5Tcopy(H5T_C_S1), sp = H5Screate(H5S_SCALAR), a = H5I_INVALID_HID;
  int rc = -1;
  if (t >= 0 && sp >= 0 && H5Tset_size(t, H5T_VARIABLE) >= 0 &&
      H5Tset_cset(t, H5T_CSET_UTF8) >= 0 &&
      (a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT)) >= 0)
    rc = H5Awrite(a, t, &value) < 0 ? -1 : 0;
  if (a >= 0) H5Aclose(a);
  if (sp >= 0) H5Sclose(sp);
  if (t >= 0) H5Tclose(t);
  return rc;
}

/* A numeric attribute: a scalar (n == 1) or a vector. */
static int tsc__h5_numbers(hid_t obj, const char *name, hid_t file_type, hid_t mem_type,
                           const void *v, hsize_t n) {
  hid_t sp = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL), a = H5I_INVALID_HID;
  int rc = -1;
  if (sp >= 0 && (a = H5Acreate2(obj, name, file_type, sp, H5P_DEFAULT, H5P_DEFAULT)) >= 0)
    rc = H5Awrite(a, mem_type, v) < 0 ? -1 : 0;
  if (a >= 0) H5Aclose(a);
  if (sp >= 0) H5Sclose(sp);
  return rc;
}

static int tsc__h5_doubles(hid_t obj, const char *name, const double *v, hsize_t n) {
  return tsc__h5_numbers(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, n);
}

static int tsc__h5_meta(hid_t f, const char *format, const tsc_file_meta *m) {
  int rc = tsc__h5_text(f, "format", format);
  rc |= tsc__h5_text(f, "program", m->program);
  rc |= tsc__h5_text(f, "version", m->version);
  rc |= tsc__h5_text(f, "robot", m->robot_json);
  rc |= tsc__h5_text(f, "request_id", m->request_id);
  rc |= tsc__h5_text(f, "request", m->request);
  if (m->rate_hz > 0) rc |= tsc__h5_doubles(f, "rate_hz", &m->rate_hz, 1);
  if (m->limits) {
    const tsk_limits *l = m->limits;
    rc |= tsc__h5_doubles(f, "limit_stroke_half_m", &l->stroke_half_m, 1);
    rc |= tsc__h5_doubles(f, "limit_force_peak_N", &l->force_peak_N, 1);
    rc |= tsc__h5_doubles(f, "limit_speed_max_mps", &l->speed_max_mps, 1);
    rc |= tsc__h5_doubles(f, "limit_cos_phi_a_min", &l->cos_phi_a_min, 1);
    rc |= tsc__h5_doubles(f, "limit_cond_h_max", &l->cond_h_max, 1);
  }
  return rc ? -1 : 0;
}

static int tsc__h5_dataset(struct tsc__h5 *h, int i, bool compress, uint64_t n_expected) {
  const tsc__h5_col *c = &h->lay->ds[i];
  const int rank = c->width == 1 ? 1 : 2;
  const hsize_t rows = n_expected > 0 && n_expected < TSC__H5_CHUNK ? n_expected : TSC__H5_CHUNK;
  const hsize_t dims[2] = {0, 3}, maxdims[2] = {H5S_UNLIMITED, 3}, chunk[2] = {rows, 3};
  hid_t sp = H5Screate_simple(rank, dims, maxdims), pl = H5Pcreate(H5P_DATASET_CREATE);
  int rc = -1;
  if (sp >= 0 && pl >= 0 && H5Pset_chunk(pl, rank, chunk) >= 0 &&
      (!compress || (H5Pset_shuffle(pl) >= 0 && H5Pset_deflate(pl, 4) >= 0))) {
    h->ds[i] = H5Dcreate2(h->file, c->name, c->u64 ? H5T_STD_U64LE : H5T_IEEE_F64LE, sp,
                          H5P_DEFAULT, pl, H5P_DEFAULT);
    if (h->ds[i] >= 0 && tsc__h5_text(h->ds[i], "units", c->units) == 0 &&
        tsc__h5_text(h->ds[i], "columns", c->columns) == 0)
      rc = 0;
  }
  if (pl >= 0) H5Pclose(pl);
  if (sp >= 0) H5Sclose(sp);
  return rc;
}

static struct tsc__h5 *tsc__h5_open(const tsc__h5_layout *lay, const char *path, bool compress,
                                    const tsc_file_meta *meta) {
  /* Before anything else initialises the library: HDF5 1.10's exit
   * handler closes files again, and crashes on one whose close failed
   * (a full disk). */
  (void)H5dont_atexit();
  (void)H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* errors are ours to report, once */
  struct tsc__h5 *h = calloc(1, sizeof *h);
  if (!h) return NULL;
  h->lay = lay;
  for (int i = 0; i < TSC__H5_MAX_DS; i++) h->ds[i] = H5I_INVALID_HID;
  bool ok = true;
  for (int i = 0; i < lay->n_ds && ok; i++)
    ok = (h->col[i] = malloc((size_t)TSC__H5_CHUNK * (size_t)lay->ds[i].width * 8)) != NULL;
  h->file = ok ? H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT) : H5I_INVALID_HID;
  ok = h->file >= 0 && tsc__h5_meta(h->file, lay->format, meta) == 0;
  for (int i = 0; i < lay->n_ds && ok; i++)
    ok = tsc__h5_dataset(h, i, compress, meta->n_samples) == 0;
  if (!ok) {
    h->failed = true;
    (void)tsc__h5_close(h, NULL, false);
    return NULL;
  }
  return h;
}

struct tsc__h5 *tsc__h5_create(const char *path, bool compress, const tsc_file_meta *meta) {
  return tsc__h5_open(&tsc__h5_samples, path, compress, meta);
}

struct tsc__h5 *tsc__h5_create_measured(const char *path, bool compress,
                                        const tsc_file_meta *meta) {
  return tsc__h5_open(&tsc__h5_measured, path, compress, meta);
}

/* Writes the gathered rows at the end of each dataset. */
static int tsc__h5_flush(struct tsc__h5 *h) {
  if (h->n_buf == 0 || h->failed) return h->failed ? -1 : 0;
  for (int i = 0; i < h->lay->n_ds && !h->failed; i++) {
    const tsc__h5_col *c = &h->lay->ds[i];
    const int rank = c->width == 1 ? 1 : 2;
    const hsize_t start[2] = {h->n_written, 0}, count[2] = {h->n_buf, 3},
                  size[2] = {h->n_written + h->n_buf, 3};
    hid_t fs = H5I_INVALID_HID, ms = H5I_INVALID_HID;
    h->failed = H5Dset_extent(h->ds[i], size) < 0 || (fs = H5Dget_space(h->ds[i])) < 0 ||
                H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL) < 0 ||
                (ms = H5Screate_simple(rank, count, NULL)) < 0 ||
                H5Dwrite(h->ds[i], c->u64 ? H5T_NATIVE_UINT64 : H5T_NATIVE_DOUBLE, ms, fs,
                         H5P_DEFAULT, h->col[i]) < 0;
    if (ms >= 0) H5Sclose(ms);
    if (fs >= 0) H5Sclose(fs);
  }
  h->n_written += h->n_buf;
  h->n_buf = 0;
  return h->failed ? -1 : 0;
}

double *tsc__h5_cell(struct tsc__h5 *h, int ds) {
  return (double *)h->col[ds] + (size_t)h->lay->ds[ds].width * h->n_buf;
}

uint64_t *tsc__h5_cell_u64(struct tsc__h5 *h, int ds) {
  return (uint64_t *)h->col[ds] + (size_t)h->lay->ds[ds].width * h->n_buf;
}

int tsc__h5_row_done(struct tsc__h5 *h) {
  if (h->failed) return -1;
  return ++h->n_buf == TSC__H5_CHUNK ? tsc__h5_flush(h) : 0;
}

int tsc__h5_write(struct tsc__h5 *h, const tsk_sample *s, size_t n) {
  for (size_t k = 0; k < n && !h->failed; k++) {
    const tsk_sample *x = &s[k];
    *tsc__h5_cell(h, 0) = x->t_s;
    *tsc__h5_cell(h, 1) = x->p[TSK_AXIS_X];
    *tsc__h5_cell(h, 2) = x->p[TSK_AXIS_Y];
    *tsc__h5_cell(h, 3) = x->p[TSK_AXIS_THETA];
    memcpy(tsc__h5_cell(h, 4), x->rho_m, sizeof x->rho_m);
    memcpy(tsc__h5_cell(h, 5), x->rhodot_mps, sizeof x->rhodot_mps);
    memcpy(tsc__h5_cell(h, 6), x->rhoddot_mps2, sizeof x->rhoddot_mps2);
    memcpy(tsc__h5_cell(h, 7), x->tau_N, sizeof x->tau_N);
    if (tsc__h5_row_done(h) != 0) return -1;
  }
  return h->failed ? -1 : 0;
}

int tsc__h5_attr_doubles(struct tsc__h5 *h, const char *name, const double *v, size_t n) {
  if (h->failed || tsc__h5_doubles(h->file, name, v, n) != 0) h->failed = true;
  return h->failed ? -1 : 0;
}

int tsc__h5_attr_u64(struct tsc__h5 *h, const char *name, uint64_t v) {
  if (h->failed ||
      tsc__h5_numbers(h->file, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &v, 1) != 0)
    h->failed = true;
  return h->failed ? -1 : 0;
}

static int tsc__h5_summary(hid_t f, const tsk_summary *s) {
  const int32_t n_violated = s->n_violated;
  int rc = tsc__h5_doubles(f, "summary_peak_rho_m", s->peak_rho_m, 3);
  rc |= tsc__h5_doubles(f, "summary_peak_rho_t_s", s->peak_rho_t_s, 3);
  rc |= tsc__h5_doubles(f, "summary_peak_rhodot_mps", s->peak_rhodot_mps, 3);
  rc |= tsc__h5_doubles(f, "summary_peak_rhodot_t_s", s->peak_rhodot_t_s, 3);
  rc |= tsc__h5_doubles(f, "summary_peak_tau_N", s->peak_tau_N, 3);
  rc |= tsc__h5_doubles(f, "summary_peak_tau_t_s", s->peak_tau_t_s, 3);
  rc |= tsc__h5_doubles(f, "summary_min_cos_phi_a", &s->min_cos_phi_a, 1);
  rc |= tsc__h5_doubles(f, "summary_max_cond_h", &s->max_cond_h, 1);
  rc |= tsc__h5_numbers(f, "summary_n_violated", H5T_STD_I32LE, H5T_NATIVE_INT32, &n_violated, 1);
  if (s->first_q >= 0) {
    char what[256];
    (void)tsk_violation_describe(s, s->first_q, s->first_j, what, sizeof what);
    rc |= tsc__h5_text(f, "summary_first_violation", what);
  }
  return rc ? -1 : 0;
}

int tsc__h5_close(struct tsc__h5 *h, const tsk_summary *summary, bool complete) {
  if (h->file >= 0 && !h->failed) {
    const uint64_t n = h->n_written + h->n_buf;
    const uint8_t done = complete ? 1 : 0;
    h->failed = tsc__h5_flush(h) != 0 ||
                tsc__h5_numbers(h->file, "n_samples", H5T_STD_U64LE, H5T_NATIVE_UINT64, &n, 1) ||
                tsc__h5_numbers(h->file, "complete", H5T_STD_U8LE, H5T_NATIVE_UINT8, &done, 1) ||
                (summary && tsc__h5_summary(h->file, summary) != 0);
  }
  for (int i = 0; i < h->lay->n_ds; i++)
    if (h->ds[i] >= 0 && H5Dclose(h->ds[i]) < 0) h->failed = true;
  /* Closing writes what HDF5 still holds (a full disk may show only here). */
  if (h->file >= 0 && H5Fclose(h->file) < 0) h->failed = true;
  const int rc = h->failed ? -1 : 0;
  for (int i = 0; i < h->lay->n_ds; i++) free(h->col[i]);
  free(h);
  return rc;
}
