/*
 * The names trishake-web answers to (prefix tsweb_host): its guard against
 * DNS rebinding. A page of another site whose name the attacker re-points
 * at the gateway's address reaches it in the victim's browser as "same
 * origin": its Origin and its Host header both carry the attacker's name,
 * so only the Host header's name itself tells. An IP address or localhost
 * cannot be re-pointed; any other name must be one the user gave
 * (--allow-host).
 */
#ifndef TRISHAKE_WEB_HOST_H
#define TRISHAKE_WEB_HOST_H

#include <stddef.h>

typedef enum tsweb_host_verdict {
  TSWEB_HOST_OK = 0,    /* an IP address, localhost (*.localhost), or an allowed name */
  TSWEB_HOST_UNKNOWN,   /* a DNS name not allowed: refuse (403) */
  TSWEB_HOST_MALFORMED, /* not HOST[:PORT]: refuse (400) */
} tsweb_host_verdict;

/* Judges a request's Host header value ("name", "name:8080", "[::1]:8080";
 * NULL, as an HTTP/1.0 request may send, is OK: no browser omits it).
 * `allowed`: the --allow-host names, compared without case. */
tsweb_host_verdict tsweb_host_check(const char *host_header, const char *const *allowed,
                                    size_t n_allowed);

#endif
