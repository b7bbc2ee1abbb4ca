/* notify-listen SOCKET SECONDS: a stand-in for systemd's notification
 * socket. Binds an AF_UNIX datagram socket at SOCKET and prints every
 * message it receives (one per line, newlines inside shown as ';') until
 * SECONDS pass or a message contains STOPPING=1. Exit 0, 1 on error. */
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: notify-listen SOCKET SECONDS\n");
    return 1;
  }
  struct sockaddr_un sa;
  memset(&sa, 0, sizeof sa);
  sa.sun_family = AF_UNIX;
  if (strlen(argv[1]) >= sizeof sa.sun_path) {
    fprintf(stderr, "notify-listen: socket path too long\n");
    return 1;
  }
  strcpy(sa.sun_path, argv[1]);
  int fd = socket(AF_UNIX, SOCK_DGRAM, 0);
  if (fd < 0 || bind(fd, (struct sockaddr *)&sa, sizeof sa) < 0) {
    perror("notify-listen");
    return 1;
  }
  double end = now_s() + atof(argv[2]);
  int status = 0;
  for (double left; (left = end - now_s()) > 0;) {
    struct pollfd p = {.fd = fd, .events = POLLIN, .revents = 0};
    if (poll(&p, 1, (int)(left * 1000) + 1) <= 0)
      continue;
    char buf[4096];
    ssize_t n = recv(fd, buf, sizeof buf - 1, 0);
    if (n < 0) {
      status = 1;
      break;
    }
    buf[n] = 0;
    for (char *c = buf; *c; c++)
      *c = *c == '\n' ? ';' : *c;
    printf("%s\n", buf);
    fflush(stdout);
    if (strstr(buf, "STOPPING=1"))
      break;
  }
  close(fd);
  unlink(argv[1]);
  return status;
}
