# trishaked, the DDS daemon, and bench-server, its benchmark.
add_executable(trishaked
  src/main.c
  src/config.c
  src/log.c
  src/common.c
  src/idset.c
  src/dds_setup.c
  src/dispatch.c
  src/validate.c
  src/publish.c
  src/routes.c
  src/predict_worker.c
  src/run_executor.c
  src/ramp_down.c
  src/pacing.c
  src/monitor.c
  src/control.c
  src/record_play.c
)
# POSIX.1-2008: clock_nanosleep, sigwait, strsignal (the tree is strict C11).
target_compile_definitions(trishaked PRIVATE TRISHAKE_VERSION="${PROJECT_VERSION}" _POSIX_C_SOURCE=200809L)
find_package(Threads REQUIRED)
target_link_libraries(trishaked PRIVATE trishake_wire trishake_io trishake_records trishake_model
  Threads::Threads m)

# The loopback Cyclone configuration tests and demos use.
set(TRISHAKE_CYCLONE_LOOPBACK ${CMAKE_CURRENT_SOURCE_DIR}/etc/cyclonedds-loopback.xml
    CACHE INTERNAL "Cyclone DDS configuration for one host without multicast")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_server.c)
  add_executable(bench-server bench/bench_server.c)
  target_compile_definitions(bench-server PRIVATE _DEFAULT_SOURCE
    TRISHAKE_CYCLONE_LOOPBACK="${TRISHAKE_CYCLONE_LOOPBACK}")
  target_link_libraries(bench-server PRIVATE trishake_ddsclient trishake_client trishake_wire Threads::Threads m)
endif()
