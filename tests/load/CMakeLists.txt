# Load and soak: one daemon, 8 long-lived predict clients (loadgen), 32
# monitors and a run for TRISHAKE_SOAK_S seconds (loopback, harness.sh).
# The sanitized build soaks for a shorter time: there the point is that the
# leak check at the daemon's exit passes after real load.
add_executable(loadgen loadgen.c)
target_link_libraries(loadgen PRIVATE trishake_ddsclient trishake_client)
set_target_properties(loadgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

if(TRISHAKE_SANITIZE)
  set(TRISHAKE_SOAK_S 60)
else()
  set(TRISHAKE_SOAK_S 180)
endif()
find_program(TRISHAKE_SH sh REQUIRED)
add_test(NAME load_soak COMMAND ${TRISHAKE_SH} ${CMAKE_CURRENT_SOURCE_DIR}/test_soak.sh)
set_tests_properties(load_soak PROPERTIES
  TIMEOUT 600
  ENVIRONMENT "TRISHAKE_BIN=${CMAKE_BINARY_DIR}/bin;TRISHAKE_TESTBIN=${CMAKE_BINARY_DIR}/tests;TRISHAKE_CYCLONE_XML=${TRISHAKE_CYCLONE_LOOPBACK};TRISHAKE_SOAK_S=${TRISHAKE_SOAK_S}"
  RUN_SERIAL TRUE)
