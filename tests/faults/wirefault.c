/*
 * wirefault: loss, delay and reordering on a test's own link, in user space,
 * for kernels without sch_netem. iptables sends the packets to be disturbed
 * to an NFQUEUE (`-j NFQUEUE --queue-num Q`); this program takes each one,
 * drops it with probability LOSS_PCT, or holds it for a delay drawn
 * uniformly from [DELAY_MS - JITTER_MS, DELAY_MS + JITTER_MS] and lets it go
 * then. Packets held for different times overtake each other: that is the
 * reordering (counted as verdicts given out of arrival order).
 *
 *   wirefault QUEUE LOSS_PCT DELAY_MS JITTER_MS SEED
 *
 * Runs until SIGTERM or SIGINT, then prints one line
 *
 *   wirefault: packets N, dropped N, delayed N (mean X ms), reordered N
 *
 * and exits 0 (1 when the queue cannot be opened, 2 on bad arguments).
 * Packets still held at the end are let go.
 */
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <arpa/inet.h>
#include <sys/socket.h>
#include <linux/netfilter.h>
#include <libnetfilter_queue/libnetfilter_queue.h>

enum { MAX_HELD = 65536 };

typedef struct held {
  uint32_t id;
  uint64_t arrival; /* arrival order */
  double due_s;
} held;

typedef struct state {
  struct nfq_q_handle *qh;
  double loss, delay_s, jitter_s;
  unsigned seed;
  held *held;
  size_t n_held;
  uint64_t packets, dropped, delayed, reordered, last_released;
  double delay_sum_s;
} state;

static volatile sig_atomic_t stop;
static void on_signal(int sig) {
  (void)sig;
  stop = 1;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Uniform in [0, 1), from the test's seed (repeatable draws). */
static double uniform(state *s) { return (double)rand_r(&s->seed) / ((double)RAND_MAX + 1.0); }

static void release(state *s, size_t i) {
  held h = s->held[i];
  s->held[i] = s->held[--s->n_held];
  if (h.arrival < s->last_released)
    s->reordered++;
  else
    s->last_released = h.arrival;
  (void)nfq_set_verdict(s->qh, h.id, NF_ACCEPT, 0, NULL);
}

static int on_packet(struct nfq_q_handle *qh, struct nfgenmsg *msg, struct nfq_data *nfa,
                     void *ctx) {
  (void)msg;
  state *s = ctx;
  struct nfqnl_msg_packet_hdr *ph = nfq_get_msg_packet_hdr(nfa);
  if (!ph)
    return 0;
  uint32_t id = ntohl(ph->packet_id);
  uint64_t arrival = s->packets++;
  if (uniform(s) < s->loss) {
    s->dropped++;
    return nfq_set_verdict(qh, id, NF_DROP, 0, NULL);
  }
  double d = s->delay_s + s->jitter_s * (2 * uniform(s) - 1);
  if (d <= 0 || s->n_held == MAX_HELD)
    return nfq_set_verdict(qh, id, NF_ACCEPT, 0, NULL);
  s->held[s->n_held++] = (held){.id = id, .arrival = arrival, .due_s = now_s() + d};
  s->delayed++;
  s->delay_sum_s += d;
  return 0;
}

int main(int argc, char **argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: wirefault QUEUE LOSS_PCT DELAY_MS JITTER_MS SEED\n");
    return 2;
  }
  char *end;
  unsigned long queue = strtoul(argv[1], &end, 10);
  double loss_pct = strtod(argv[2], NULL), delay_ms = strtod(argv[3], NULL),
         jitter_ms = strtod(argv[4], NULL);
  if (*end || queue > 65535 || !(loss_pct >= 0 && loss_pct < 100) || !(delay_ms >= 0) ||
      !(jitter_ms >= 0) || jitter_ms > delay_ms) {
    fprintf(stderr, "wirefault: bad arguments (0 <= LOSS_PCT < 100, 0 <= JITTER_MS <= DELAY_MS)\n");
    return 2;
  }
  state s = {.loss = loss_pct / 100, .delay_s = delay_ms / 1e3, .jitter_s = jitter_ms / 1e3,
             .seed = (unsigned)strtoul(argv[5], NULL, 10)};
  s.held = calloc(MAX_HELD, sizeof *s.held);
  struct nfq_handle *h = nfq_open();
  if (!s.held || !h) {
    fprintf(stderr, "wirefault: nfq_open: %s\n", strerror(errno));
    return 1;
  }
  s.qh = nfq_create_queue(h, (uint16_t)queue, on_packet, &s);
  if (!s.qh || nfq_set_mode(s.qh, NFQNL_COPY_META, 0) < 0) {
    fprintf(stderr, "wirefault: queue %lu: %s\n", queue, strerror(errno));
    nfq_close(h);
    return 1;
  }
  (void)nfq_set_queue_maxlen(s.qh, MAX_HELD);
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  int fd = nfq_fd(h);
  char buf[4096] __attribute__((aligned));
  fprintf(stderr, "wirefault: queue %lu ready\n", queue);
  while (!stop) {
    double t = now_s(), next = t + 0.1;
    for (size_t i = 0; i < s.n_held;) {
      if (s.held[i].due_s <= t) {
        release(&s, i); /* the last one moved to i: look at i again */
        continue;
      }
      if (s.held[i].due_s < next)
        next = s.held[i].due_s;
      i++;
    }
    struct pollfd p = {.fd = fd, .events = POLLIN};
    int ms = (int)((next - t) * 1e3);
    if (poll(&p, 1, ms < 0 ? 0 : ms) > 0) {
      ssize_t n = recv(fd, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0)
        nfq_handle_packet(h, buf, (int)n);
    }
  }
  while (s.n_held > 0)
    release(&s, 0);
  printf("wirefault: packets %llu, dropped %llu, delayed %llu (mean %.2f ms), reordered %llu\n",
         (unsigned long long)s.packets, (unsigned long long)s.dropped,
         (unsigned long long)s.delayed, s.delayed ? 1e3 * s.delay_sum_s / (double)s.delayed : 0.0,
         (unsigned long long)s.reordered);
  nfq_destroy_queue(s.qh);
  nfq_close(h);
  free(s.held);
  return 0;
}
