# trishake-web: its command line, its JSON against trishake status, bad
# requests, aborts, and the page in headless chromium (playwright-core from npm).
tsk_add_shell_tests(web NAMES usage api abort)
# The Host guard alone (DNS rebinding), on the gateway's own source.
pkg_check_modules(TSWEB_TEST_CURL REQUIRED IMPORTED_TARGET libcurl)
tsk_add_unit_test(web_host test_host.c PkgConfig::TSWEB_TEST_CURL)
target_sources(web_host PRIVATE ${PROJECT_SOURCE_DIR}/clients/web/src/host.c)
target_include_directories(web_host PRIVATE ${PROJECT_SOURCE_DIR}/clients/web/src)
tsk_add_shell_tests(web SERIAL TIMEOUT 150 NAMES page ENV
  "TSWEB_NODE_MODULES=${PROJECT_SOURCE_DIR}/clients/web/node_modules"
  "TSWEB_SCREENSHOT=${CMAKE_BINARY_DIR}/web-monitor.png")
# Two gateways one after the other, a browser for each.
tsk_add_shell_tests(web SERIAL TIMEOUT 240 NAMES page_abort ENV
  "TSWEB_NODE_MODULES=${PROJECT_SOURCE_DIR}/clients/web/node_modules"
  "TSWEB_SCREENSHOT=${CMAKE_BINARY_DIR}/web-abort.png")
# Under DDS Security, with the test PKI that tests/security makes.
tsk_add_shell_tests(web TIMEOUT 120 NAMES secure_abort ENV
  "TRISHAKE_PKI=${CMAKE_BINARY_DIR}/tests/security/pki/main")
set_tests_properties(web_secure_abort PROPERTIES FIXTURES_REQUIRED sec_pki)
# 50 stream clients (web_streams, on bench-web's client of the stream) for
# a whole 10 kHz run (on the fake table: TSWEB_STREAMS_TABLE=virtual for the
# virtual one); TSWEB_STREAMS_S its length.
add_executable(web_streams streams.c)
target_link_libraries(web_streams PRIVATE trishake_bench_sse)
target_compile_definitions(web_streams PRIVATE _POSIX_C_SOURCE=200809L)
set_target_properties(web_streams PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
# Sanitized: a shorter run, and room for ASan's allocator warming up with
# the gateway's 50 stream threads (19 to 25 MB within 6 s, then flat); its
# leak check at the gateway's exit is what judges leaks there.
if(TRISHAKE_SANITIZE)
  set(TSWEB_STREAMS_S 10)
  set(TSWEB_RSS_SLACK_KB 40960)
else()
  set(TSWEB_STREAMS_S 30)
  set(TSWEB_RSS_SLACK_KB 8192)
endif()
tsk_add_shell_tests(web SERIAL TIMEOUT 200 NAMES stream_clients ENV
  "TSWEB_STREAMS_S=${TSWEB_STREAMS_S}" "TSWEB_RSS_SLACK_KB=${TSWEB_RSS_SLACK_KB}")
