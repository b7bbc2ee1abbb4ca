/* The threads that carry liveliness, raised above the rest of the process
 * and of the machine's ordinary work: Cyclone's receive threads renew a
 * peer's lease when its liveliness heartbeat arrives, its gc thread
 * expires leases, tev sends heartbeats and acknowledgements, and our
 * asserting thread sends the assertions. On a machine whose cores are busy with other
 * processes at the same nice, a lapse seen by a peer is then a process
 * that cannot run at all, not one waiting its turn behind a compiler. */
#define _DEFAULT_SOURCE /* syscall(SYS_gettid), DT_DIR */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "trishake/wire.h"

/* Cyclone 0.10's thread names (ddsi's create_thread calls); "recvUC" and
 * "recvMC" exist when it has one receive thread per socket. Not
 * "dq.builtins": it handles discovery (and participants' assertions, which
 * we do not use), which need not preempt a run. */
static bool carries_liveliness(const char *comm) {
  static const char *const names[] = {"recv", "recvUC", "recvMC", "tev", "gc",
                                      TSW_ALIVE_THREAD};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    if (strcmp(comm, names[i]) == 0)
      return true;
  return false;
}

static int thread_comm(const char *tid, char *buf, size_t size) {
  char path[300]; /* d_name is at most 255 */
  snprintf(path, sizeof path, "/proc/self/task/%s/comm", tid);
  FILE *f = fopen(path, "r");
  if (!f)
    return -1;
  const bool ok = fgets(buf, (int)size, f) != NULL;
  fclose(f);
  if (!ok)
    return -1;
  buf[strcspn(buf, "\n")] = '\0';
  return 0;
}

int tsw_thread_raise(pid_t tid) {
  errno = 0;
  const int base = getpriority(PRIO_PROCESS, 0);
  if (errno != 0)
    return -errno;
  return setpriority(PRIO_PROCESS, (id_t)tid, base - TSW_LIVELINESS_NICE) == 0 ? 0 : -errno;
}

int tsw_dds_threads_raise(void) {
  DIR *d = opendir("/proc/self/task");
  if (!d)
    return -errno;
  int raised = 0, err = 0;
  for (struct dirent *e; (e = readdir(d)) != NULL;) {
    char comm[32];
    if (e->d_name[0] == '.' || thread_comm(e->d_name, comm, sizeof comm) != 0 ||
        !carries_liveliness(comm))
      continue;
    const int rc = tsw_thread_raise((pid_t)strtol(e->d_name, NULL, 10));
    if (rc == 0)
      raised++;
    else if (!err)
      err = rc;
  }
  closedir(d);
  return raised > 0 || !err ? raised : err;
}
