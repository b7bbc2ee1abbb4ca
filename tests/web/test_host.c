/* trishake-web's Host guard (clients/web/src/host.h): IP addresses and
 * localhost always, other names only when allowed, and whatever names no
 * host, or hides another one, refused. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "host.h"

static const char *const allowed[] = {"bench-pc.lab", "monitor"};

static void check(const char *host, tsweb_host_verdict want) {
  const tsweb_host_verdict got = tsweb_host_check(host, allowed, 2);
  if (got != want) fail_msg("Host \"%s\": %d, expected %d", host ? host : "(none)", got, want);
}

static void test_addresses_and_localhost(void **state) {
  (void)state;
  check(NULL, TSWEB_HOST_OK); /* HTTP/1.0: no browser omits it */
  check("127.0.0.1", TSWEB_HOST_OK);
  check("127.0.0.1:8080", TSWEB_HOST_OK);
  check("10.1.2.3:80", TSWEB_HOST_OK);
  check("[::1]:8080", TSWEB_HOST_OK);
  check("[fe80::1]", TSWEB_HOST_OK);
  check("localhost", TSWEB_HOST_OK);
  check("LOCALHOST:8080", TSWEB_HOST_OK);
  check("ui.localhost:8080", TSWEB_HOST_OK);
}

static void test_allowed_names(void **state) {
  (void)state;
  check("bench-pc.lab:8080", TSWEB_HOST_OK);
  check("Bench-PC.Lab", TSWEB_HOST_OK);
  check("monitor:8080", TSWEB_HOST_OK);
  /* with nothing allowed, a name is unknown */
  assert_int_equal(tsweb_host_check("bench-pc.lab", NULL, 0), TSWEB_HOST_UNKNOWN);
}

static void test_other_names(void **state) {
  (void)state;
  check("evil.example", TSWEB_HOST_UNKNOWN);
  check("evil.example:8080", TSWEB_HOST_UNKNOWN);
  check("localhost.evil.example", TSWEB_HOST_UNKNOWN);
  check("127.0.0.1.evil.example:8080", TSWEB_HOST_UNKNOWN);
  check("bench-pc.lab.evil.example", TSWEB_HOST_UNKNOWN);
  check("evil-bench-pc.lab", TSWEB_HOST_UNKNOWN);
  check("xlocalhost", TSWEB_HOST_UNKNOWN);
}

static void test_malformed(void **state) {
  (void)state;
  check("", TSWEB_HOST_MALFORMED);
  check("evil.example@127.0.0.1", TSWEB_HOST_MALFORMED); /* a user part hiding the name */
  check("127.0.0.1/x", TSWEB_HOST_MALFORMED);
  check("127.0.0.1?x", TSWEB_HOST_MALFORMED);
  check("127.0.0.1#x", TSWEB_HOST_MALFORMED);
  check("127.0.0.1\\x", TSWEB_HOST_MALFORMED);
  check("a b", TSWEB_HOST_MALFORMED);
  check("[::1", TSWEB_HOST_MALFORMED);
  check("127.0.0.1:99999", TSWEB_HOST_MALFORMED);
  check("127.0.0.1:http", TSWEB_HOST_MALFORMED);
  char long_name[400];
  memset(long_name, 'a', sizeof long_name - 1);
  long_name[sizeof long_name - 1] = '\0';
  check(long_name, TSWEB_HOST_MALFORMED);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_addresses_and_localhost),
      cmocka_unit_test(test_allowed_names),
      cmocka_unit_test(test_other_names),
      cmocka_unit_test(test_malformed),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
