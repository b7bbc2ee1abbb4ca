# DDS tests: each starts its own trishaked on its own domain over loopback
# (server/etc/cyclonedds-loopback.xml) through harness.sh, which stops every
# process it started. Shell tests; rawpub is the raw test publisher.
add_executable(rawpub rawpub.c)
target_link_libraries(rawpub PRIVATE trishake_ddsclient)
set_target_properties(rawpub PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

find_program(TRISHAKE_SH sh REQUIRED)
foreach(t csv_identity rejections concurrent queue_abort stalled_monitor sigterm status_renew)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    add_test(NAME dds_${t} COMMAND ${TRISHAKE_SH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    set_tests_properties(dds_${t} PROPERTIES
      TIMEOUT 180
      ENVIRONMENT "TRISHAKE_BIN=${CMAKE_BINARY_DIR}/bin;TRISHAKE_TESTBIN=${CMAKE_BINARY_DIR}/tests;TRISHAKE_CYCLONE_XML=${TRISHAKE_CYCLONE_LOOPBACK}"
      # Timing-sensitive (pacing, stalled readers): alone on the machine.
      RUN_SERIAL TRUE)
  endif()
endforeach()
