/* Descriptions of the io error codes. */
#include "trishake/io.h"

const char *tsio_strerror(int err) {
  switch (err) {
  case TSIO_EIO:
    return "cannot read file";
  case TSIO_ENOMEM:
    return "out of memory";
  default:
    return tsk_strerror(err);
  }
}
