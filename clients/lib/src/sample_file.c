/* A destination of samples in either format, atomic as tsc_output: CSV
 * through the stream writer, HDF5 through libhdf5 into PATH.tmp. */
#include "client_internal.h"
#include "csv_writer.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

int tsc_format_opt(tsc_format_args *a, int opt_id, const char *arg, char *err, size_t err_size) {
  if (opt_id == TSC_OPT_COMPRESS) {
    a->compress = true;
    return 1;
  }
  if (opt_id != TSC_OPT_FORMAT) return 0;
  if (strcmp(arg, "csv") == 0)
    a->format = TSC_FORMAT_CSV;
  else if (strcmp(arg, "hdf5") == 0)
    a->format = TSC_FORMAT_HDF5;
  else {
    (void)snprintf(err, err_size, "--format: must be csv or hdf5, got '%s'", arg);
    return -1;
  }
  a->format_given = true;
  return 1;
}

static bool tsc__ends_with(const char *s, const char *tail) {
  const size_t n = strlen(s), m = strlen(tail);
  return n > m && strcmp(s + n - m, tail) == 0;
}

tsc_format tsc_format_for(const tsc_format_args *a, const char *path) {
  if (a->format_given) return a->format;
  if (path && (tsc__ends_with(path, ".h5") || tsc__ends_with(path, ".hdf5")))
    return TSC_FORMAT_HDF5;
  return TSC_FORMAT_CSV;
}

int tsc_sample_file_open(tsc_sample_file *sf, const char *path, tsc_format format,
                         bool compress, const tsc_file_meta *meta, char *err, size_t err_size) {
  memset(sf, 0, sizeof *sf);
  sf->format = format;
  sf->compress = compress;
  if (format == TSC_FORMAT_CSV) {
    const int st = tsc_output_open(&sf->out, path, err, err_size);
    if (st != TSC_EXIT_OK) return st;
    if (!(sf->csv = tsc__csv_writer_new(sf->out.f, true))) {
      (void)snprintf(err, err_size, "%s: out of memory", tsc_output_name(&sf->out));
      tsc_output_discard(&sf->out);
      return TSC_EXIT_ERROR;
    }
    return TSC_EXIT_OK;
  }
  int st = tsc_output_open_file(&sf->out, path, err, err_size);
  if (st != TSC_EXIT_OK) return st;
  const tsc_file_meta none = {0};
  sf->h5 = tsc__h5_create(sf->out.tmp_path, compress, meta ? meta : &none);
  if (!sf->h5) {
    const int e = errno;
    (void)snprintf(err, err_size, "%s: cannot create the HDF5 file%s%s", sf->out.tmp_path,
                   e ? ": " : "", e ? strerror(e) : "");
    tsc_output_discard(&sf->out);
    return TSC_EXIT_ERROR;
  }
  return TSC_EXIT_OK;
}

int tsc_sample_file_write(tsc_sample_file *sf, const tsk_sample *s, size_t n) {
  int rc;
  if (sf->h5)
    rc = tsc__h5_write(sf->h5, s, n);
  else
    rc = (sf->rows == 0 && n > 0 && tsc_csv_write_header(sf->out.f) != 0) ||
                 tsc__csv_writer_write(sf->csv, s, n) != 0
             ? -1
             : 0;
  if (rc == 0) sf->rows += n;
  return rc;
}

/* Joins the CSV's worker (every row is in the stream already) and
 * completes the HDF5 part; on failure says so in err and discards. */
static int tsc__finish(tsc_sample_file *sf, const tsk_summary *summary, bool complete,
                       char *err, size_t err_size) {
  tsc__csv_writer_free(sf->csv);
  sf->csv = NULL;
  if (!sf->h5) return 0;
  const int rc = tsc__h5_close(sf->h5, summary, complete);
  sf->h5 = NULL;
  if (rc != 0) {
    const int e = errno;
    (void)snprintf(err, err_size, "%s: writing the HDF5 file failed%s%s", sf->out.tmp_path,
                   e ? ": " : "", e ? strerror(e) : "");
    tsc_output_discard(&sf->out);
    return -1;
  }
  return 0;
}

int tsc_sample_file_commit(tsc_sample_file *sf, const tsk_summary *summary, char *err,
                           size_t err_size) {
  if (tsc__finish(sf, summary, true, err, err_size) != 0) return TSC_EXIT_ERROR;
  return tsc_output_commit(&sf->out, err, err_size);
}

int tsc_sample_file_keep_partial(tsc_sample_file *sf, const tsk_summary *summary, char *kept,
                                 size_t kept_size, char *err, size_t err_size) {
  if (tsc__finish(sf, summary, false, err, err_size) != 0) return TSC_EXIT_ERROR;
  return tsc_output_keep_partial(&sf->out, kept, kept_size, err, err_size);
}

void tsc_sample_file_discard(tsc_sample_file *sf) {
  tsc__csv_writer_free(sf->csv);
  sf->csv = NULL;
  if (sf->h5) (void)tsc__h5_close(sf->h5, NULL, false);
  sf->h5 = NULL;
  tsc_output_discard(&sf->out);
}

const char *tsc_sample_file_name(const tsc_sample_file *sf) { return tsc_output_name(&sf->out); }
