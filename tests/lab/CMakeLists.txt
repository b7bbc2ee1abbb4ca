# Lab tests: several benches on one domain (loopback, harness.sh), and
# clients on other "hosts" (network namespaces joined by veth pairs; needs
# root and `ip netns`, and says so when they are missing).
find_program(TRISHAKE_SH sh REQUIRED)
foreach(t benches netns)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    add_test(NAME lab_${t} COMMAND ${TRISHAKE_SH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    set_tests_properties(lab_${t} PROPERTIES
      TIMEOUT 240
      ENVIRONMENT "TRISHAKE_BIN=${CMAKE_BINARY_DIR}/bin;TRISHAKE_TESTBIN=${CMAKE_BINARY_DIR}/tests;TRISHAKE_CYCLONE_XML=${TRISHAKE_CYCLONE_LOOPBACK};TRISHAKE_ETC=${PROJECT_SOURCE_DIR}/server/etc"
      RESOURCE_LOCK trishake_dds)
  endif()
endforeach()
