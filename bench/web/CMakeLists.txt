# bench-web: trishake-web's figures (bench_web.c), and trishake_bench_sse,
# the clients of its event stream that bench-web and tests/web share.
pkg_check_modules(CURL REQUIRED IMPORTED_TARGET libcurl)
find_package(Threads REQUIRED)
add_library(trishake_bench_sse STATIC sse.c)
target_include_directories(trishake_bench_sse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trishake_bench_sse PUBLIC PkgConfig::CURL PkgConfig::JANSSON Threads::Threads)
# clock_gettime, nanosleep, strdup under strict C11.
target_compile_definitions(trishake_bench_sse PRIVATE _POSIX_C_SOURCE=200809L)

add_executable(bench-web bench_web.c)
target_link_libraries(bench-web PRIVATE trishake_bench_sse trishake_bench_proc trishake_ddsclient
  trishake_client m)
target_compile_definitions(bench-web PRIVATE _DEFAULT_SOURCE _POSIX_C_SOURCE=200809L
  TRISHAKE_CYCLONE_LOOPBACK="${PROJECT_SOURCE_DIR}/server/etc/cyclonedds-loopback.xml"
  TSB_WEB_FPS_JS="${CMAKE_CURRENT_SOURCE_DIR}/web_fps.cjs"
  TSB_NODE_MODULES="${PROJECT_SOURCE_DIR}/clients/web/node_modules")
