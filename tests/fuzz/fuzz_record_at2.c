/*
 * fuzz_record_at2: the PEER .AT2 / .DT2 reader (tsr_read_at2_stream,
 * records/include/trishake/records.h) on arbitrary bytes, then a short pass
 * of an accepted record through processing, splines and the model. The
 * checks are in fuzz_records_common.h.
 */
#include "fuzz_records_common.h"

static int read_at2(FILE *in, const char *label, tsr_record **out, tsk_diag *diag) {
  return tsr_read_at2_stream(in, label, TSK_AXIS_X, out, diag);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  tsf_read_and_check(data, size, read_at2, "fuzz.at2");
  /* A bad axis is an argument error, whatever the text. */
  if (size < 64) {
    FILE *in = fmemopen((void *)"x", 1, "rb");
    TSF_CHECK(in != NULL, "fmemopen failed");
    tsr_record *rec = NULL;
    TSF_CHECK(tsr_read_at2_stream(in, "fuzz.at2", 3, &rec, NULL) == TSR_EINVAL && !rec,
              "axis 3 accepted");
    fclose(in);
  }
  return 0;
}
