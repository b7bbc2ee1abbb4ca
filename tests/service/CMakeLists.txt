# Service tests: the daemon's --check-config, and the installed layout (the
# DEB built by CPack from the install() rules, unpacked into a scratch root).
# notify-listen: a stand-in for systemd's notification socket.
add_executable(notify-listen notify_listen.c)
target_compile_definitions(notify-listen PRIVATE _POSIX_C_SOURCE=200809L)
set_target_properties(notify-listen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
set(TSV_ENV "TRISHAKE_VERSION=${PROJECT_VERSION}" "TRISHAKE_SOURCE=${PROJECT_SOURCE_DIR}"
  "TRISHAKE_BUILD=${CMAKE_BINARY_DIR}")
# --check-config starts no DDS; notify starts the daemon; cpack runs in the
# build dir: not alongside another cpack.
tsk_add_shell_tests(service TIMEOUT 300 LOCK NONE ENV ${TSV_ENV} NAMES check_config)
tsk_add_shell_tests(service TIMEOUT 300 ENV ${TSV_ENV} NAMES notify)
tsk_add_shell_tests(service TIMEOUT 300 LOCK trishake_cpack ENV ${TSV_ENV} NAMES package)
