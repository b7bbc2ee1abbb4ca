/* Reading an HDF5 attribute in a cmocka test (include after tsc_test.h
 * and hdf5.h): a failed read fails the test. */
#ifndef TSC_TEST_H5_ATTR_H
#define TSC_TEST_H5_ATTR_H

/* A string attribute of obj (variable-length UTF-8), malloc'd. */
static inline char *text_attr(hid_t obj, const char *name) {
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  assert_true(a >= 0);
  hid_t t = H5Tcopy(H5T_C_S1);
  assert_true(t >= 0 && H5Tset_size(t, H5T_VARIABLE) >= 0 &&
              H5Tset_cset(t, H5T_CSET_UTF8) >= 0);
  char *v = NULL;
  assert_true(H5Aread(a, t, &v) >= 0);
  char *copy = strdup(v);
  H5free_memory(v);
  H5Tclose(t);
  H5Aclose(a);
  return copy;
}

#endif
