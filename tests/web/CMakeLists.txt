# trishake-web: its command line, its JSON against trishake status, bad
# requests, and the page in headless chromium (playwright-core from npm).
tsk_add_shell_tests(web NAMES usage api)
tsk_add_shell_tests(web SERIAL TIMEOUT 150 NAMES page ENV
  "TSWEB_NODE_MODULES=${PROJECT_SOURCE_DIR}/clients/web/node_modules"
  "TSWEB_SCREENSHOT=${CMAKE_BINARY_DIR}/web-monitor.png")
# 50 stream clients (web_streams, on bench-web's client of the stream) for
# a whole 10 kHz run on the virtual table; TRISHAKE_WEB_STREAMS_S its length.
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
