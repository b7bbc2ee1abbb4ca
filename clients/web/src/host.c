/* The Host guard (host.h), on libcurl's URL parser: it splits HOST[:PORT],
 * brackets and all, and refuses what is no host. */
#include "host.h"

#include <arpa/inet.h>
#include <curl/curl.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

static int is_ip(const char *host) {
  unsigned char addr[16];
  const size_t n = strlen(host);
  if (n > 2 && host[0] == '[' && host[n - 1] == ']') {
    char v6[64];
    if (n - 2 >= sizeof v6) return 0;
    memcpy(v6, host + 1, n - 2);
    v6[n - 2] = '\0';
    return inet_pton(AF_INET6, v6, addr) == 1;
  }
  return inet_pton(AF_INET, host, addr) == 1;
}

/* localhost, or a name under it (RFC 6761: browsers resolve them to
 * loopback themselves, never through DNS). */
static int is_localhost(const char *host) {
  static const char suffix[] = ".localhost";
  const size_t n = strlen(host), k = sizeof suffix - 1;
  return strcasecmp(host, "localhost") == 0 || (n > k && strcasecmp(host + n - k, suffix) == 0);
}

tsweb_host_verdict tsweb_host_check(const char *host_header, const char *const *allowed,
                                    size_t n_allowed) {
  if (!host_header) return TSWEB_HOST_OK;
  /* Only an authority: a user part, a path, a query, a fragment or a space
   * would let the parser find another host in it ("evil@127.0.0.1"). */
  if (!host_header[0] || strpbrk(host_header, "@/\\?# \t\r\n") || strlen(host_header) > 255)
    return TSWEB_HOST_MALFORMED;
  char url[300];
  snprintf(url, sizeof url, "http://%s/", host_header);
  CURLU *u = curl_url();
  char *host = NULL;
  tsweb_host_verdict v = TSWEB_HOST_MALFORMED;
  if (u && curl_url_set(u, CURLUPART_URL, url, 0) == CURLUE_OK &&
      curl_url_get(u, CURLUPART_HOST, &host, 0) == CURLUE_OK && host) {
    v = is_ip(host) || is_localhost(host) ? TSWEB_HOST_OK : TSWEB_HOST_UNKNOWN;
    for (size_t i = 0; v == TSWEB_HOST_UNKNOWN && i < n_allowed; i++)
      if (strcasecmp(host, allowed[i]) == 0) v = TSWEB_HOST_OK;
  }
  curl_free(host);
  curl_url_cleanup(u);
  return v;
}
