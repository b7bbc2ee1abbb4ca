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
tsk_add_shell_tests(load SERIAL TIMEOUT 600 NAMES soak ENV "TRISHAKE_SOAK_S=${TRISHAKE_SOAK_S}")
