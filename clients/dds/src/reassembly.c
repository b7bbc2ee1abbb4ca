#include "reassembly.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct tsdc_pending {
  uint32_t seq, count;
  bool have_cmd, have_force, last;
  tsk_sample *rows;
  size_t rows_cap; /* samples rows has room for */
  tsdc_pending *next;
};

void tsdc_reassembly_init(tsdc_reassembly *r, double rate_hz) {
  memset(r, 0, sizeof *r);
  r->rate_hz = rate_hz;
}

static void pending_free(tsdc_pending *p) {
  free(p->rows);
  free(p);
}

void tsdc_reassembly_fini(tsdc_reassembly *r) {
  while (r->head) {
    tsdc_pending *p = r->head;
    r->head = p->next;
    pending_free(p);
  }
  while (r->spare) {
    tsdc_pending *p = r->spare;
    r->spare = p->next;
    pending_free(p);
  }
  r->tail = NULL;
  r->n_spare = 0;
}

/* A slot for a block of `count` samples, with room for its rows when
 * they are wanted: a recycled one when one is big enough (no allocation,
 * no zeroing: command and force unpack write every field of every row
 * before the block is handed on). */
static tsdc_pending *slot_new(tsdc_reassembly *r, uint32_t count, bool rows) {
  size_t need = count ? count : 1;
  tsdc_pending *p = r->spare;
  if (p) {
    r->spare = p->next;
    r->n_spare--;
  } else if (!(p = calloc(1, sizeof *p))) {
    return NULL;
  }
  if (rows && p->rows_cap < need) {
    free(p->rows);
    p->rows_cap = 0;
    if (!(p->rows = malloc(need * sizeof *p->rows))) {
      free(p);
      return NULL;
    }
    p->rows_cap = need;
  }
  p->next = NULL;
  p->have_cmd = p->have_force = false;
  return p;
}

/* Keeps a few emptied slots for the next blocks. */
static void slot_recycle(tsdc_reassembly *r, tsdc_pending *p) {
  enum { SPARE_MAX = 8 };
  if (r->n_spare >= SPARE_MAX) {
    pending_free(p);
    return;
  }
  p->next = r->spare;
  r->spare = p;
  r->n_spare++;
}

/* The pending block with this header's seq, created when new. Each stream
 * arrives in order, so the block is the head (the stream behind) or
 * after the tail (the stream ahead): O(1); a walk only otherwise. */
static tsdc_pending *slot(tsdc_reassembly *r, const trishake_BlockHeader *h, bool rows) {
  tsdc_pending *p = NULL;
  if (r->head && r->head->seq == h->block_seq)
    p = r->head;
  else if (r->tail && r->tail->seq == h->block_seq)
    p = r->tail;
  if (p)
    return p->count == h->count ? p : NULL;
  tsdc_pending **pp = &r->head;
  if (r->tail && r->tail->seq < h->block_seq)
    pp = &r->tail->next;
  else
    while (*pp && (*pp)->seq < h->block_seq)
      pp = &(*pp)->next;
  if (*pp && (*pp)->seq == h->block_seq)
    return (*pp)->count == h->count ? *pp : NULL;
  if (!(p = slot_new(r, h->count, rows)))
    return NULL;
  p->seq = h->block_seq;
  p->count = h->count;
  p->last = h->last;
  p->next = *pp;
  *pp = p;
  if (!p->next)
    r->tail = p;
  return p;
}

/* Hands every complete block at the head to the callback, in order. */
static int emit(tsdc_reassembly *r, const tsdc_callbacks *cb) {
  while (r->head && r->head->seq == r->next_emit && r->head->have_cmd && r->head->have_force) {
    tsdc_pending *p = r->head;
    r->head = p->next;
    if (!r->head)
      r->tail = NULL;
    int rc = cb && cb->rows ? cb->rows(cb->ctx, p->rows, p->count) : 0;
    r->samples += p->count;
    r->next_emit++;
    if (p->last)
      r->complete = true;
    slot_recycle(r, p);
    if (rc != 0) {
      snprintf(r->error, sizeof r->error, "writing the results failed");
      return -1;
    }
  }
  return 0;
}

static int accept_header(tsdc_reassembly *r, const trishake_BlockHeader *h, uint32_t *next,
                         const char *what) {
  if (r->error[0])
    return -1;
  if (h->block_seq != *next) {
    snprintf(r->error, sizeof r->error, "%s blocks %u..%u of %s were lost (got block %u)", what,
             (unsigned)*next, (unsigned)h->block_seq - 1u, h->request_id, (unsigned)h->block_seq);
    return -1;
  }
  (*next)++;
  if (h->last)
    r->last_seen = true;
  return 0;
}

/* The slot of a block whose header and lengths were accepted, or NULL
 * with r->error set. */
static tsdc_pending *accept_block(tsdc_reassembly *r, const trishake_BlockHeader *h,
                                  uint32_t *next, const char *what, int length_check, bool rows) {
  if (accept_header(r, h, next, what) < 0 || length_check < 0)
    return NULL;
  tsdc_pending *p = slot(r, h, rows);
  if (!p)
    snprintf(r->error, sizeof r->error, "block %u: out of memory or count mismatch",
             (unsigned)h->block_seq);
  return p;
}

int tsdc_reassembly_command(tsdc_reassembly *r, const trishake_CommandBlock *b,
                            const tsdc_callbacks *cb) {
  const bool rows = cb && cb->rows;
  tsdc_pending *p = accept_block(r, &b->hdr, &r->next_cmd, "CommandBlock",
                                 r->error[0] ? -1 : tsw_command_check(b, r->error, sizeof r->error),
                                 rows);
  if (!p)
    return -1;
  if (rows)
    tsw_command_unpack(b, r->rate_hz, p->rows);
  p->have_cmd = true;
  return emit(r, cb);
}

int tsdc_reassembly_force(tsdc_reassembly *r, const trishake_ForceBlock *b,
                          const tsdc_callbacks *cb) {
  const bool rows = cb && cb->rows;
  tsdc_pending *p = accept_block(r, &b->hdr, &r->next_force, "ForceBlock",
                                 r->error[0] ? -1 : tsw_force_check(b, r->error, sizeof r->error),
                                 rows);
  if (!p)
    return -1;
  if (rows)
    tsw_force_unpack(b, p->rows);
  p->have_force = true;
  return emit(r, cb);
}
