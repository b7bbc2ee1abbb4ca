/* Reading datasets back from an HDF5 file of ours (the tracking picture of
 * a measured file, plot.c): whole datasets of doubles, shapes checked. */
#include "client_internal.h"

#include <hdf5.h>
#include <stdlib.h>
#include <string.h>

/* Dataset `name` of f into a new array of rows x width doubles (*rows:
 * its rows, or the rows it must have when not 0). Returns 0 or -1. */
static int read_one(hid_t f, const char *path, const char *name, size_t width, double **out,
                    size_t *rows, char *err, size_t err_size) {
  hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  hid_t sp = d >= 0 ? H5Dget_space(d) : H5I_INVALID_HID;
  hsize_t dims[2] = {0, 0};
  const int rank = sp >= 0 ? H5Sget_simple_extent_dims(sp, dims, NULL) : -1;
  int rc = -1;
  if (d < 0 || rank < 0) {
    (void)snprintf(err, err_size, "%s: no dataset %s", path, name);
  } else if (rank != (width == 1 ? 1 : 2) || (rank == 2 && dims[1] != width) ||
             (*rows && dims[0] != *rows) || dims[0] == 0) {
    (void)snprintf(err, err_size, "%s: dataset %s is not %s%zu rows%s", path, name,
                   *rows ? "" : "one or more ", *rows, width == 1 ? "" : " of 3");
  } else if (!(*out = malloc((size_t)dims[0] * width * sizeof **out))) {
    (void)snprintf(err, err_size, "%s: out of memory reading %s", path, name);
  } else if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, *out) < 0) {
    (void)snprintf(err, err_size, "%s: reading dataset %s failed", path, name);
    free(*out);
    *out = NULL;
  } else {
    *rows = (size_t)dims[0];
    rc = 0;
  }
  if (sp >= 0) (void)H5Sclose(sp);
  if (d >= 0) (void)H5Dclose(d);
  return rc;
}

int tsc__h5_read_columns(const char *path, const char *const *names, const size_t *widths,
                         int n, double **out, size_t *rows, char *err, size_t err_size) {
  (void)H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* errors are ours to report, once */
  for (int i = 0; i < n; i++) out[i] = NULL;
  *rows = 0;
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    (void)snprintf(err, err_size, "%s: not an HDF5 file that can be read", path);
    return -1;
  }
  int rc = 0;
  for (int i = 0; i < n && rc == 0; i++)
    rc = read_one(f, path, names[i], widths[i], &out[i], rows, err, err_size);
  (void)H5Fclose(f);
  if (rc != 0)
    for (int i = 0; i < n; i++) {
      free(out[i]);
      out[i] = NULL;
    }
  return rc;
}
