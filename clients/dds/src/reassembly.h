/* Rebuilding a request's rows from its CommandBlock and ForceBlock
 * streams. Each stream arrives in order (one reliable writer each), so a
 * block_seq other than the next expected one means blocks were lost. */
#ifndef TSDC_REASSEMBLY_H
#define TSDC_REASSEMBLY_H

#include "trishake/ddsclient.h"

typedef struct tsdc_pending tsdc_pending;

typedef struct tsdc_reassembly {
  double rate_hz;
  uint32_t next_cmd, next_force; /* next block_seq expected on each stream */
  uint32_t next_emit;
  tsdc_pending *head, *tail;     /* blocks with one part so far, by seq */
  tsdc_pending *spare;           /* emptied slots kept for reuse */
  unsigned n_spare;
  bool last_seen, complete;      /* the last block was emitted */
  uint64_t samples;
  char error[256];               /* set once a gap or bad block was seen */
} tsdc_reassembly;

void tsdc_reassembly_init(tsdc_reassembly *r, double rate_hz);
void tsdc_reassembly_fini(tsdc_reassembly *r);
/* Add one block; completed blocks are handed to cb->rows in order (no
 * rows are built without it). Returns
 * 0, or -1 (r->error says why, or the callback failed). */
int tsdc_reassembly_command(tsdc_reassembly *r, const trishake_CommandBlock *b,
                            const tsdc_callbacks *cb);
int tsdc_reassembly_force(tsdc_reassembly *r, const trishake_ForceBlock *b,
                          const tsdc_callbacks *cb);

#endif
