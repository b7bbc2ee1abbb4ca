# Fault tests (issue 6): a submitting client killed mid-run (both
# policies), the daemon SIGKILLed and restarted on its state directory, a
# predict reader killed mid-delivery, a flood of requests, and a lossy link
# between two network namespaces (nftables drops; needs root). Shell tests on
# tests/dds/harness.sh (each its own domain, 120..139, loopback; every
# process bounded and stopped); `latency` is their well-behaved predict
# client that prints submit-to-first-block times, tests/dds/rawpub floods.
add_executable(latency latency.c)
target_link_libraries(latency PRIVATE trishake_ddsclient)
set_target_properties(latency PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

find_program(TRISHAKE_SH sh REQUIRED)
foreach(t client_lost daemon_killed reader_killed flood lossy_wire)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    add_test(NAME faults_${t} COMMAND ${TRISHAKE_SH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    set_tests_properties(faults_${t} PROPERTIES
      TIMEOUT 120
      ENVIRONMENT "TRISHAKE_BIN=${CMAKE_BINARY_DIR}/bin;TRISHAKE_TESTBIN=${CMAKE_BINARY_DIR}/tests;TRISHAKE_CYCLONE_XML=${TRISHAKE_CYCLONE_LOOPBACK};TRISHAKE_ETC=${PROJECT_SOURCE_DIR}/server/etc"
      # Timing is measured (detection, latency): alone on the machine.
      RUN_SERIAL TRUE
      RESOURCE_LOCK trishake_dds)
  endif()
endforeach()
