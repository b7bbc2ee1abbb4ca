/* A record file as a displacement to play: read, and process when it is an
 * acceleration. */
#include "internal.h"

int tsr_load_motion(const char *path, int axis, const tsr_process_opts *opts, tsr_record **disp,
                    tsk_diag *diag) {
  if (!disp) return tsk_diag_fail(diag, TSR_EINVAL, "load: NULL output");
  *disp = NULL;
  tsr_record *rec = NULL;
  int err = tsr_read_file(path, axis, &rec, diag);
  if (err) return err;
  if (rec->kind == TSR_DISPLACEMENT) {
    *disp = rec;
    return TSR_OK;
  }
  err = tsr_process(rec, opts, disp, diag);
  tsr_record_free(rec);
  return err;
}
