# trishake_ddsclient (prefix tsdc_): the DDS side of every trishake
# subcommand that talks to a daemon (submit, monitor, status, abort) and of
# the benchmark, and of trishake-web; the JSON of what they know (ddsjson.h,
# jansson). Topics and QoS come from trishake_wire (idl/).
add_library(trishake_ddsclient STATIC
  src/session.c
  src/submit.c
  src/reassembly.c
  src/monitor.c
  src/servers.c
  src/tables.c
  src/abort.c
  src/json.c
)
target_include_directories(trishake_ddsclient PUBLIC include PRIVATE src)
target_compile_definitions(trishake_ddsclient PRIVATE _POSIX_C_SOURCE=200809L)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TSDC_JANSSON REQUIRED IMPORTED_TARGET jansson)
target_link_libraries(trishake_ddsclient PUBLIC trishake_wire trishake_client trishake_model Threads::Threads
  PkgConfig::TSDC_JANSSON)
