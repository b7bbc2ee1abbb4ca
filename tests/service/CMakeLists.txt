# Service tests: the daemon's --check-config, and the installed layout (the
# DEB built by CPack from the install() rules, unpacked into a scratch root).
find_program(TRISHAKE_SH sh REQUIRED)
# notify-listen: a stand-in for systemd's notification socket.
add_executable(notify-listen notify_listen.c)
target_compile_definitions(notify-listen PRIVATE _POSIX_C_SOURCE=200809L)
set_target_properties(notify-listen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
set(TSV_ENV "TRISHAKE_VERSION=${PROJECT_VERSION};TRISHAKE_BIN=${CMAKE_BINARY_DIR}/bin;TRISHAKE_TESTBIN=${CMAKE_BINARY_DIR}/tests;TRISHAKE_SOURCE=${PROJECT_SOURCE_DIR};TRISHAKE_BUILD=${CMAKE_BINARY_DIR};TRISHAKE_CYCLONE_XML=${TRISHAKE_CYCLONE_LOOPBACK}")
foreach(t check_config notify package)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    add_test(NAME service_${t} COMMAND ${TRISHAKE_SH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    set_tests_properties(service_${t} PROPERTIES TIMEOUT 300 ENVIRONMENT "${TSV_ENV}")
    if(t STREQUAL notify)
      set_tests_properties(service_${t} PROPERTIES RESOURCE_LOCK trishake_dds)
    endif()
  endif()
endforeach()
if(TEST service_package)
  # cpack runs in the build dir: not alongside another cpack.
  set_tests_properties(service_package PROPERTIES RESOURCE_LOCK trishake_cpack)
endif()
