/*
 * trishake io: typed reading of JSON objects (jansson), shared by every JSON
 * reader in trishake (robot files, the daemon's config), so that all of them
 * refuse the same mistakes with the same kind of message:
 *
 *   "<source>: <key path>: <what is wrong>"   e.g.
 *   "trishaked.json: dds.domain_id: must be an integer in [0, 232], got 300"
 *
 * and syntax errors as "<source>:<line>:<column>: <jansson's text>".
 *
 * Use:
 *   json_t *root;
 *   int rc = tsio_json_load_file(path, &root, diag);     // or tsio_json_parse
 *   if (rc) return rc;
 *   tsio_json_ctx c;
 *   tsio_json_ctx_init(&c, path, diag);
 *   static const char *const known[] = {"rate_hz", "name", NULL};
 *   rc = tsio_json_check_keys(&c, root, known);
 *   if (rc == 0) rc = tsio_json_get_number(&c, root, "rate_hz", &cfg.rate_hz, false);
 *   ...
 *   json_decref(root);
 *
 * Getters return 1 when the key was present and its value stored in *dst,
 * 0 when it is absent and not required (*dst untouched: set the default
 * first), and TSK_EINVAL (with the diag filled, *dst untouched) when it is
 * absent but required, of the wrong type or out of range. So `rc < 0` is the
 * error test. Every function that fills a diag also returns its code.
 */
#ifndef TRISHAKE_IO_JSON_H
#define TRISHAKE_IO_JSON_H

#include <jansson.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "trishake/model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Largest file tsio_json_load_file reads (a config or robot file is tiny;
 * anything this big is a mistake, e.g. a data file passed by error). */
#define TSIO_JSON_FILE_MAX ((size_t)16 * 1024 * 1024)

/* Parses `len` bytes of `text` with jansson (duplicate keys refused; the top
 * level must be an object). `source` names the text in messages (NULL:
 * "<input>"). Returns TSK_OK with *root a new reference (json_decref it), or
 * TSK_EINVAL (syntax error, with line and column; or not an object) with
 * *root = NULL. */
int tsio_json_parse(const char *source, const char *text, size_t len, json_t **root,
                    tsk_diag *diag);

/* Reads the file at `path` and parses it as tsio_json_parse (messages name
 * `path`). Returns TSK_OK with *root a new reference, or TSIO_EIO (cannot
 * open or read: "path: No such file or directory"), TSK_ERANGE (larger than
 * TSIO_JSON_FILE_MAX), TSIO_ENOMEM, TSK_EINVAL (as tsio_json_parse), with
 * *root = NULL. */
int tsio_json_load_file(const char *path, json_t **root, tsk_diag *diag);

/* Where in which document an object sits, for messages. */
typedef struct tsio_json_ctx {
  const char *source; /* file name or "<input>"; borrowed, must outlive the ctx */
  char path[128];     /* key path of the object: "" at the top, "limits", "dds.qos" */
  tsk_diag *diag;     /* receives errors; may be NULL */
} tsio_json_ctx;

/* A context for the top-level object of `source` (NULL: "<input>"). */
void tsio_json_ctx_init(tsio_json_ctx *c, const char *source, tsk_diag *diag);

/* Formats "<source>: <path>.<key>: <fmt...>" into c->diag and returns
 * TSK_EINVAL: for checks a reader makes itself ("must be > rate_hz"), so
 * they read like the getters' messages. `key` may be NULL (names the
 * object itself; "<source>: <what>" at the top level). */
int tsio_json_fail(const tsio_json_ctx *c, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Refuses any key of `obj` not in `known` (a NULL-terminated list):
 * returns TSK_OK, or TSK_EINVAL naming the first unknown key
 * ("limits.stroke_half: unknown key"). */
int tsio_json_check_keys(const tsio_json_ctx *c, json_t *obj, const char *const known[]);

/* A finite number (JSON integer or real). */
int tsio_json_get_number(const tsio_json_ctx *c, json_t *obj, const char *key, double *dst,
                         bool required);

/* An array of exactly `n` finite numbers into dst[0 .. n-1] (all or nothing). */
int tsio_json_get_numbers(const tsio_json_ctx *c, json_t *obj, const char *key, double *dst,
                          size_t n, bool required);

/* A JSON integer in [min, max] (a real such as 1.0 or 1e3 is refused). */
int tsio_json_get_uint(const tsio_json_ctx *c, json_t *obj, const char *key, uint64_t min,
                       uint64_t max, uint64_t *dst, bool required);

/* true or false. */
int tsio_json_get_bool(const tsio_json_ctx *c, json_t *obj, const char *key, bool *dst,
                       bool required);

/* A string, copied NUL-terminated into buf[0 .. size-1]; refused when it
 * does not fit (size - 1 bytes at most). */
int tsio_json_get_string(const tsio_json_ctx *c, json_t *obj, const char *key, char *buf,
                         size_t size, bool required);

/* A nested object: on 1, *child is a borrowed reference (valid while `obj`
 * is) and *child_ctx its context (path "<path>.<key>") for reading it with
 * the calls above. *child and *child_ctx are untouched otherwise. */
int tsio_json_get_object(const tsio_json_ctx *c, json_t *obj, const char *key, json_t **child,
                         tsio_json_ctx *child_ctx, bool required);

#ifdef __cplusplus
}
#endif

#endif /* TRISHAKE_IO_JSON_H */
