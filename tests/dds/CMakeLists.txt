# DDS tests: each starts its own trishaked on its own domain over loopback
# (server/etc/cyclonedds-loopback.xml) through harness.sh, which stops every
# process it started. Shell tests; rawpub is the raw test publisher.
# testtool: what the test tools share (options, entities, stop on signals).
add_library(trishake_testtool STATIC testtool.c)
target_include_directories(trishake_testtool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trishake_testtool PUBLIC trishake_wire)
add_executable(rawpub rawpub.c)
target_link_libraries(rawpub PRIVATE trishake_testtool trishake_ddsclient)
target_compile_definitions(rawpub PRIVATE _POSIX_C_SOURCE=200809L) # clock_gettime
set_target_properties(rawpub PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
# faketable: a table that echoes its bench's commands with a known error
# and stops itself where told (the daemon's table tests, without table/),
# and says what a daemon would for the clients' tests (monitor, status,
# submit --measured, replay); --secure for the security tests.
add_executable(faketable faketable.c fake_feedback.c fake_daemon.c)
target_compile_definitions(faketable PRIVATE _DEFAULT_SOURCE)
target_link_libraries(faketable PRIVATE trishake_testtool trishake_ddsclient)
set_target_properties(faketable PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# Timing-sensitive (pacing, stalled readers): alone on the machine.
tsk_add_shell_tests(dds SERIAL NAMES
  csv_identity rejections concurrent queue_abort abort_all no_server_hint monitor_no_server status_long
  submit_summary stalled_monitor sigterm status_renew abort_states sigterm_pass one_commander
  submit_interrupt robot_defaults table_wait table_fault table_lost table_status submit_measured
  submit_measured_h5 predict_not_kept
  realtime)
