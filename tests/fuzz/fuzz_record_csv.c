/*
 * fuzz_record_csv: the plain CSV record reader (tsr_read_csv_stream,
 * records/include/trishake/records.h) on arbitrary bytes, then a short pass
 * of an accepted record through processing, splines and the model. The
 * checks are in fuzz_records_common.h.
 */
#include "fuzz_records_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  tsf_read_and_check(data, size, tsr_read_csv_stream, "fuzz.csv");
  return 0;
}
