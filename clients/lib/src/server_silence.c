/* When a client takes a daemon for gone (see tsc_server_silence_s). */
#include "trishake/client.h"

double tsc_server_silence_s(double monitor_rate_hz) {
  /* Three periods: a late sample or two on a loaded host is not a death.
   * The floor: at 50 Hz three periods are 60 ms, less than a scheduler
   * hiccup of a busy CI machine. */
  const double periods_s = monitor_rate_hz > 0 ? 3.0 / monitor_rate_hz : 0.0;
  return periods_s > TSC_SERVER_SILENCE_MIN_S ? periods_s : TSC_SERVER_SILENCE_MIN_S;
}
