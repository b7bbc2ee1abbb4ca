/* Sample rows of the CSV formatted on two threads (internal, tsc__).
 *
 * A writer owns one formatting worker for its whole life. Each write of
 * enough rows is cut into blocks; the caller and the worker both format
 * blocks, whichever is free takes the next one, and the caller alone
 * writes them to the stream in row order (no lock held over the I/O). A
 * write returns once all its rows are in the stream, so the samples are
 * the caller's again. Memory: TSC__CSV_SLOTS blocks, whatever the length.
 * The text is the same to the byte as tsc_csv_write_samples'. */
#ifndef TRISHAKE_CSV_WRITER_H
#define TRISHAKE_CSV_WRITER_H

#include "client_internal.h"

#include <stdint.h>
#include <stdio.h>

/* Rows a block; blocks in flight (formatted, not yet written). */
enum { TSC__CSV_BLOCK_ROWS = 256, TSC__CSV_SLOTS = 4 };
/* Fewer rows than this in one write: the caller formats them alone (one
 * block cannot be shared, and waking the worker for it only costs). */
enum { TSC__CSV_TWO_THREADS_MIN = 2 * TSC__CSV_BLOCK_ROWS };

typedef struct tsc__csv_writer tsc__csv_writer;

/* A writer of rows to `f` (not owned), with a worker when `two_threads`
 * and the thread can be created (else the caller formats everything: not
 * an error). Returns NULL when out of memory (errno ENOMEM). */
tsc__csv_writer *tsc__csv_writer_new(FILE *f, bool two_threads);

/* Writes one row per sample, as tsc_csv_write_samples. Returns 0, or -1
 * on a stream error (errno set; no block after the failed one is written,
 * and the worker is idle again: the caller discards the file). */
int tsc__csv_writer_write(tsc__csv_writer *w, const tsk_sample *s, size_t n);

/* 2 when a worker formats beside the caller, 1 when not. */
int tsc__csv_writer_threads(const tsc__csv_writer *w);

/* Blocks the worker has formatted so far (the rest were the caller's). */
uint64_t tsc__csv_writer_worker_blocks(tsc__csv_writer *w);

/* Stops and joins the worker, frees `w` (NULL: nothing). The stream is
 * left open and unflushed. */
void tsc__csv_writer_free(tsc__csv_writer *w);

#endif
