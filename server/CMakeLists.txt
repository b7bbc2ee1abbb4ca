# trishaked, the DDS daemon: a small main over the daemon's library
# (trishaked_core, which the daemon's unit tests and fuzzers link too), and
# bench-server, its benchmark.
add_library(trishaked_core STATIC
  src/config.c
  src/log.c
  src/common.c
  src/idset.c
  src/life_table.c
  src/life_set.c
  src/dds_setup.c
  src/dispatch.c
  src/validate.c
  src/publish.c
  src/routes.c
  src/predict_worker.c
  src/pass.c
  src/cache.c
  src/run_executor.c
  src/pacing.c
  src/monitor.c
  src/control.c
  src/record_play.c
  src/journal.c
  src/statuses.c
  src/threads.c
  src/claim.c
  src/table.c
  src/table_rules.c
)
# POSIX.1-2008: clock_nanosleep, sigwait, strsignal (the tree is strict C11).
target_compile_definitions(trishaked_core PUBLIC TRISHAKE_VERSION="${PROJECT_VERSION}"
  _POSIX_C_SOURCE=200809L)
target_include_directories(trishaked_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(trishaked_core PUBLIC trishake_wire trishake_io trishake_records
  trishake_model Threads::Threads m)
add_executable(trishaked src/main.c)
# libsystemd: sd_notify (READY=1, STOPPING=1) under Type=notify.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
target_link_libraries(trishaked PRIVATE trishaked_core PkgConfig::SYSTEMD)

# The loopback Cyclone configuration tests and demos use.
set(TRISHAKE_CYCLONE_LOOPBACK ${CMAKE_CURRENT_SOURCE_DIR}/etc/cyclonedds-loopback.xml
    CACHE INTERNAL "Cyclone DDS configuration for one host without multicast")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_server.c)
  add_executable(bench-server bench/bench_server.c)
  target_compile_definitions(bench-server PRIVATE _DEFAULT_SOURCE
    TRISHAKE_CYCLONE_LOOPBACK="${TRISHAKE_CYCLONE_LOOPBACK}")
  target_link_libraries(bench-server PRIVATE trishake_bench_proc trishake_ddsclient trishake_client trishake_wire Threads::Threads m)
endif()
# The pass on its worker alone and shared at every size (its own pass.c,
# without the daemon's TSD_PASS_SHARED_MIN): where the helpers pay.
add_executable(bench-pass bench/bench_pass.c src/pass.c)
target_compile_definitions(bench-pass PRIVATE TSD_PASS_SHARED_MIN=1)
target_link_libraries(bench-pass PRIVATE trishaked_core)

# ---- install: the daemon as a service -------------------------------------
# trishaked goes to sbin: it is a system daemon that systemd starts (Debian
# policy and the FHS put daemons in /usr/sbin); admins run it by hand only
# for --check-config. The config and the unit name installed paths, which
# are known only at install time (CPack installs with prefix /usr whatever
# this build was configured with), so they are written then, from the
# templates in etc/.
install(TARGETS trishaked RUNTIME DESTINATION sbin)
set(TSD_GEN ${CMAKE_CURRENT_BINARY_DIR}/installed)
install(CODE "
  set(TRISHAKE_SBIN \"\${CMAKE_INSTALL_PREFIX}/sbin\")
  set(TRISHAKE_DATA_DIR \"\${CMAKE_INSTALL_PREFIX}/share/trishake\")
  set(TRISHAKE_DOC_DIR \"\${CMAKE_INSTALL_PREFIX}/share/doc/trishake\")
  set(TRISHAKE_ROBOT_INSTALLED \"\${CMAKE_INSTALL_PREFIX}/share/trishake/robots/paper-3prr.json\")
  set(TRISHAKE_CONFIG_DIR /etc/trishake)
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/etc/trishaked@.service.in\"
                 \"${TSD_GEN}/trishaked@.service\" @ONLY)
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/etc/trishaked.json.in\"
                 \"${TSD_GEN}/trishaked.json\" @ONLY)
")
install(FILES ${TSD_GEN}/trishaked@.service DESTINATION lib/systemd/system)
# /etc, not PREFIX/etc: the one place a Debian admin looks (a conffile in
# the package, see cmake/Packaging.cmake).
install(FILES ${TSD_GEN}/trishaked.json DESTINATION /etc/trishake)
# bench-1 is the default bench id: `systemctl start trishaked@bench-1` reads
# /etc/trishake/bench-1.json, so that instance works as installed.
install(FILES ${TSD_GEN}/trishaked.json DESTINATION /etc/trishake RENAME bench-1.json)
# Cyclone DDS configurations: loopback (one host), and the two examples for
# a lab network (multicast, unicast peers) that a site copies and edits.
foreach(xml cyclonedds-loopback.xml cyclonedds-multicast.xml cyclonedds-unicast.xml)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/etc/${xml})
    install(FILES etc/${xml} DESTINATION share/trishake)
  endif()
endforeach()
# The documentation as the top README links it: README.md,
# server/README.md, docs/ (model.md, the plot).
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/trishake)
install(FILES README.md DESTINATION share/doc/trishake/server)
install(FILES ${PROJECT_SOURCE_DIR}/docs/model.md ${PROJECT_SOURCE_DIR}/docs/replay-elcentro-rho.png
  ${PROJECT_SOURCE_DIR}/docs/web-monitor.png
        DESTINATION share/doc/trishake/docs)
