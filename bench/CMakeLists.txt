# trishake_bench_proc: the benchmarks' child processes (bench-server,
# bench-table), so that each starts and stops them one way.
add_library(trishake_bench_proc STATIC proc.c)
target_include_directories(trishake_bench_proc PUBLIC include)
# fork, kill, waitpid, nanosleep under strict C11.
target_compile_definitions(trishake_bench_proc PRIVATE _POSIX_C_SOURCE=200809L)
# bench-web (web/): the web gateway's figures, where the gateway is built.
if(TRISHAKE_DDS AND TRISHAKE_WEB)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
  add_subdirectory(web)
endif()
