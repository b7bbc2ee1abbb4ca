# One folder per area, one file per behaviour. Every test runs under CTest;
# networked tests use loopback only, each on its own DDS domain id.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# tsk_add_unit_test(NAME SOURCE LIBS...): a cmocka test program and its CTest entry.
function(tsk_add_unit_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE PkgConfig::CMOCKA ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 120)
endfunction()

# tsk_add_shell_tests(PREFIX NAMES name... [TIMEOUT s] [SERIAL] [LOCK name|NONE]
#                     [ENV VAR=value...]): a CTest entry PREFIX_NAME for each
# test_NAME.sh of the calling folder, run by sh with what tests/dds/harness.sh
# reads (TRISHAKE_BIN, TRISHAKE_TESTBIN, TRISHAKE_CYCLONE_XML, TRISHAKE_ETC)
# and ENV. They take the resource lock trishake_dds unless LOCK says
# otherwise (DDS tests each use their own domain, but paced runs must not
# share the CPUs); SERIAL runs them alone on the machine (timing measured).
find_program(TRISHAKE_SH sh REQUIRED)
# Where the shell tests take the clients from: this build's, unless another
# build's are named (tools/dev's ThreadSanitizer pass checks the daemon with
# the plain build's clients: Debian's Cyclone DDS is not instrumented, and
# TSan-built clients crashed at exit inside it).
set(TRISHAKE_CLIENT_BIN ${CMAKE_BINARY_DIR}/bin CACHE PATH "Clients for the shell tests")
function(tsk_add_shell_tests prefix)
  cmake_parse_arguments(T "SERIAL" "TIMEOUT;LOCK" "NAMES;ENV" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 180)
  endif()
  if(NOT T_LOCK)
    set(T_LOCK trishake_dds)
  endif()
  set(env
    "TRISHAKE_BIN=${TRISHAKE_CLIENT_BIN}"
    "TRISHAKE_DAEMON_BIN=${CMAKE_BINARY_DIR}/bin/trishaked"
    "TRISHAKE_TESTBIN=${TRISHAKE_CLIENT_BIN}/../tests"
    "TRISHAKE_CYCLONE_XML=${TRISHAKE_CYCLONE_LOOPBACK}"
    "TRISHAKE_ETC=${PROJECT_SOURCE_DIR}/server/etc"
    ${T_ENV})
  foreach(t ${T_NAMES})
    set(script ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
    if(NOT EXISTS ${script})
      message(FATAL_ERROR "tsk_add_shell_tests: no ${script}")
    endif()
    add_test(NAME ${prefix}_${t} COMMAND ${TRISHAKE_SH} ${script})
    # 77: the test cannot run here (no root, no network namespaces) and
    # says why; CTest reports it as skipped, not passed or failed.
    set_tests_properties(${prefix}_${t} PROPERTIES TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${env}"
      SKIP_RETURN_CODE 77)
    if(NOT T_LOCK STREQUAL "NONE")
      set_tests_properties(${prefix}_${t} PROPERTIES RESOURCE_LOCK ${T_LOCK})
    endif()
    if(T_SERIAL)
      set_tests_properties(${prefix}_${t} PROPERTIES RUN_SERIAL TRUE)
    endif()
  endforeach()
endfunction()

set(areas model io table cli records records-cli fuzz)
if(TRISHAKE_DDS)
  list(APPEND areas wire server dds fastdds security service lab load faults)
endif()
if(TRISHAKE_DDS AND TRISHAKE_WEB)
  list(APPEND areas web)
endif()
foreach(area ${areas})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
