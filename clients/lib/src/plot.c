/* Running gnuplot: a script and a data file in a fresh temporary directory,
 * gnuplot spawned on them (no shell), its status and output checked, the
 * directory removed. */
#include "plot_internal.h"

#include "client_internal.h"

#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

static const char *const tsc__plot_record_names[TSC_PLOT_COUNT] = {"ground.png", "rho.png",
                                                                   "tau.png"};

const char *tsc_plot_file_name(int which) {
  return which >= 0 && which < TSC_PLOT_COUNT ? tsc__plot_record_names[which] : NULL;
}

/* The temporary directory and its three files. */
typedef struct tsc__plot_tmp {
  char dir[4096], data[4200], script[4200], log[4200];
} tsc__plot_tmp;

static int tsc__plot_tmp_make(tsc__plot_tmp *t, char *err, size_t err_size) {
  const char *base = getenv("TMPDIR");
  (void)snprintf(t->dir, sizeof t->dir, "%s/trishake-plot-XXXXXX", base && *base ? base : "/tmp");
  if (!mkdtemp(t->dir)) {
    (void)snprintf(err, err_size, "plot: temporary directory %s: %s", t->dir, strerror(errno));
    return -1;
  }
  (void)snprintf(t->data, sizeof t->data, "%s/data.csv", t->dir);
  (void)snprintf(t->script, sizeof t->script, "%s/plot.gp", t->dir);
  (void)snprintf(t->log, sizeof t->log, "%s/gnuplot.log", t->dir);
  return 0;
}

static void tsc__plot_tmp_remove(const tsc__plot_tmp *t) {
  /* Best effort: what is left in TMPDIR is harmless and named. */
  (void)remove(t->data);
  (void)remove(t->script);
  (void)remove(t->log);
  (void)rmdir(t->dir);
}

/* Writes one file with `fill`; -1 with err on any stream error. */
static int tsc__plot_file(const char *path, int (*fill)(FILE *, const void *), const void *ctx,
                          char *err, size_t err_size) {
  FILE *f = fopen(path, "w");
  int bad = !f || fill(f, ctx) != 0;
  if (f && fclose(f) != 0) bad = 1;
  if (bad) (void)snprintf(err, err_size, "plot: writing %s: %s", path, strerror(errno));
  return bad ? -1 : 0;
}

typedef struct tsc__plot_job {
  const tsk_sample *s;
  size_t n;
  const char *out_dir, *title;
  const tsk_limits *lim;
  double peak_rho_m, peak_tau_N;
} tsc__plot_job;

static int tsc__plot_fill_data(FILE *f, const void *ctx) {
  const tsc__plot_job *j = ctx;
  return tsc__plot_write_data(f, j->s, j->n);
}

static int tsc__plot_fill_script(FILE *f, const char *data_path, const void *ctx) {
  const tsc__plot_job *j = ctx;
  return tsc__plot_write_script(f, data_path, j->out_dir, j->title, j->lim, j->peak_rho_m,
                                j->peak_tau_N);
}

/* The first line gnuplot printed, for the message. */
static void tsc__plot_log_line(const char *log, char *line, size_t size) {
  line[0] = '\0';
  FILE *f = fopen(log, "r");
  if (!f) return;
  while (fgets(line, (int)size, f) && strspn(line, " \t\n") == strlen(line)) {
  }
  (void)fclose(f);
  line[strcspn(line, "\n")] = '\0';
}

/* gnuplot SCRIPT, stdin from /dev/null, stdout and stderr into the log. */
static int tsc__plot_spawn(const tsc__plot_tmp *t, char *err, size_t err_size) {
  posix_spawn_file_actions_t fa;
  if (posix_spawn_file_actions_init(&fa) != 0) {
    (void)snprintf(err, err_size, "plot: out of memory");
    return -1;
  }
  int rc = posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  if (!rc)
    rc = posix_spawn_file_actions_addopen(&fa, 1, t->log, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (!rc) rc = posix_spawn_file_actions_adddup2(&fa, 1, 2);
  char prog[] = "gnuplot";
  char script[sizeof t->script];
  (void)snprintf(script, sizeof script, "%s", t->script);
  char *argv[] = {prog, script, NULL};
  pid_t pid = 0;
  if (!rc) rc = posix_spawnp(&pid, prog, &fa, NULL, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    (void)snprintf(err, err_size, "plot: cannot run gnuplot (%s; Debian: gnuplot-nox)",
                   strerror(rc));
    return -1;
  }
  int wst = 0;
  pid_t w;
  while ((w = waitpid(pid, &wst, 0)) < 0 && errno == EINTR) {
  }
  if (w != pid || !WIFEXITED(wst) || WEXITSTATUS(wst) != 0) {
    char line[256];
    tsc__plot_log_line(t->log, line, sizeof line);
    (void)snprintf(err, err_size, "plot: gnuplot failed (%s): %s",
                   w != pid ? "lost" : WIFEXITED(wst) ? "exit status" : "killed",
                   line[0] ? line : "no output");
    return -1;
  }
  return 0;
}

/* Each picture exists and starts with the PNG signature: gnuplot can exit
 * 0 having drawn nothing (an unwritable output is only a warning). */
static int tsc__plot_check_outputs(const char *dir, const char *const *names, int n_names,
                                   char *err, size_t err_size) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (int i = 0; i < n_names; i++) {
    char path[4096];
    (void)snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    unsigned char head[8] = {0};
    FILE *f = fopen(path, "rb");
    const size_t got = f ? fread(head, 1, sizeof head, f) : 0;
    if (f) (void)fclose(f);
    if (got != sizeof head || memcmp(head, sig, sizeof sig) != 0) {
      (void)snprintf(err, err_size, "plot: gnuplot did not write a PNG at %s", path);
      return -1;
    }
  }
  return 0;
}

/* One gnuplot run: the data file (data NULL: none), the script (it gets
 * the data file's path), gnuplot, the pictures `names` checked. */
typedef struct tsc__plot_run_spec {
  int (*data)(FILE *f, const void *ctx);
  int (*script)(FILE *f, const char *data_path, const void *ctx);
  const void *ctx;
  const char *const *names;
  int n_names;
} tsc__plot_run_spec;

typedef struct tsc__plot_script_job {
  const tsc__plot_run_spec *spec;
  const char *data_path;
} tsc__plot_script_job;

static int tsc__plot_fill_any_script(FILE *f, const void *ctx) {
  const tsc__plot_script_job *j = ctx;
  return j->spec->script(f, j->data_path, j->spec->ctx);
}

static int tsc__plot_run(const char *dir, const tsc__plot_run_spec *spec, char *err,
                         size_t err_size) {
  tsc__plot_tmp t;
  if (tsc__plot_tmp_make(&t, err, err_size) != 0) return -1;
  int rc = spec->data ? tsc__plot_file(t.data, spec->data, spec->ctx, err, err_size) : 0;
  const tsc__plot_script_job sj = {spec, t.data};
  if (!rc) rc = tsc__plot_file(t.script, tsc__plot_fill_any_script, &sj, err, err_size);
  if (!rc) rc = tsc__plot_spawn(&t, err, err_size);
  tsc__plot_tmp_remove(&t);
  if (!rc) rc = tsc__plot_check_outputs(dir, spec->names, spec->n_names, err, err_size);
  return rc;
}

int tsc_plot_record(const char *dir, const char *title, const tsk_sample *s, size_t n,
                    const tsk_limits *lim, char *err, size_t err_size) {
  if (n < 2) {
    (void)snprintf(err, err_size, "plot: %zu samples, need at least 2", n);
    return -1;
  }
  tsc__plot_job job = {.s = s, .n = n, .out_dir = dir, .title = title, .lim = lim};
  tsc__plot_peaks(s, n, &job.peak_rho_m, &job.peak_tau_N);
  const tsc__plot_run_spec spec = {tsc__plot_fill_data, tsc__plot_fill_script, &job,
                                   tsc__plot_record_names, TSC_PLOT_COUNT};
  return tsc__plot_run(dir, &spec, err, err_size);
}

typedef struct tsc__plot_measured_job {
  const char *dir, *title, *measured_path;
  const tsc_plot_spectra *sp;
  /* A measured HDF5 file's t_s, rho_cmd_m, rho_m, err_m (rows of 1, 3, 3,
   * 3), written to the data file as binary rows of 10 doubles. */
  double *cols[4];
  size_t rows;
} tsc__plot_measured_job;

static int tsc__plot_tracking_data(FILE *f, const void *ctx) {
  const tsc__plot_measured_job *j = ctx;
  for (size_t i = 0; i < j->rows; i++) {
    double row[10] = {j->cols[0][i]};
    for (int c = 1; c < 4; c++) memcpy(row + 1 + 3 * (c - 1), j->cols[c] + 3 * i, 3 * sizeof(double));
    if (fwrite(row, sizeof row, 1, f) != 1) return -1;
  }
  return 0;
}

static int tsc__plot_tracking_fill(FILE *f, const char *data_path, const void *ctx) {
  const tsc__plot_measured_job *j = ctx;
  const bool binary = j->cols[0] != NULL;
  return tsc__plot_tracking_script(f, binary ? data_path : j->measured_path, binary, j->dir,
                                   j->title);
}

int tsc_plot_tracking(const char *dir, const char *title, const char *measured_path,
                      tsc_format format, char *err, size_t err_size) {
  static const char *const names[] = {"tracking.png"};
  tsc__plot_measured_job job = {dir, title, measured_path, NULL, {NULL}, 0};
  if (format == TSC_FORMAT_HDF5) {
    static const char *const ds[4] = {"t_s", "rho_cmd_m", "rho_m", "err_m"};
    static const size_t widths[4] = {1, 3, 3, 3};
    if (tsc__h5_read_columns(measured_path, ds, widths, 4, job.cols, &job.rows, err, err_size) !=
        0)
      return -1;
  }
  const tsc__plot_run_spec spec = {job.cols[0] ? tsc__plot_tracking_data : NULL,
                                   tsc__plot_tracking_fill, &job, names, 1};
  const int rc = tsc__plot_run(dir, &spec, err, err_size);
  for (int c = 0; c < 4; c++) free(job.cols[c]);
  return rc;
}

static int tsc__plot_spectrum_fill_data(FILE *f, const void *ctx) {
  return tsc__plot_spectrum_data(f, ((const tsc__plot_measured_job *)ctx)->sp);
}

static int tsc__plot_spectrum_fill(FILE *f, const char *data_path, const void *ctx) {
  const tsc__plot_measured_job *j = ctx;
  return tsc__plot_spectrum_script(f, data_path, j->dir, j->title, j->sp);
}

int tsc_plot_spectrum(const char *dir, const char *title, const tsc_plot_spectra *sp, char *err,
                      size_t err_size) {
  if (sp->np < 2) {
    (void)snprintf(err, err_size, "plot: %zu periods, need at least 2", sp->np);
    return -1;
  }
  if (!sp->reference_name || !sp->compared_name) {
    (void)snprintf(err, err_size, "plot: a spectrum without a name");
    return -1;
  }
  static const char *const names[] = {"spectrum.png"};
  const tsc__plot_measured_job job = {dir, title, NULL, sp, {NULL}, 0};
  const tsc__plot_run_spec spec = {tsc__plot_spectrum_fill_data, tsc__plot_spectrum_fill, &job,
                                   names, 1};
  return tsc__plot_run(dir, &spec, err, err_size);
}
