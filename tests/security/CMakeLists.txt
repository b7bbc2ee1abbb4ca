# DDS Security tests: a test PKI made once (fixture sec_make_pki, with
# build/bin/trishake-make-pki), then secure daemons and clients on domains
# 100..119, each test on its own, over loopback (in a network namespace of
# its own when allowed, as tests/fastdds), every process bounded and stopped.
find_program(TRISHAKE_SH sh REQUIRED)
set(pki ${CMAKE_CURRENT_BINARY_DIR}/pki)
set(env
  "TRISHAKE_BIN=${CMAKE_BINARY_DIR}/bin"
  "TRISHAKE_TESTBIN=${CMAKE_BINARY_DIR}/tests"
  "TRISHAKE_CYCLONE_XML=${TRISHAKE_CYCLONE_LOOPBACK}"
  "TRISHAKE_FASTDDS_XML=${PROJECT_SOURCE_DIR}/clients/fastdds/etc/fastdds-loopback.xml"
  "TRISHAKE_PKI=${pki}/main"
  "TRISHAKE_PKI_HIGH=${pki}/high")

# main: the four identities, operator2 (bench-2 only), expired (--days -1);
# high: another CA, its daemon's GUID above its clients'.
set(mk ${CMAKE_BINARY_DIR}/bin/trishake-make-pki)
add_test(NAME sec_make_pki COMMAND ${TRISHAKE_SH} -c
  "rm -rf '${pki}' && '${mk}' '${pki}/main' 2>/dev/null && '${mk}' --bench bench-2 --add operator2:operator '${pki}/main' 2>/dev/null && '${mk}' --days -1 --add expired:operator '${pki}/main' 2>/dev/null && '${mk}' --daemon-guid high '${pki}/high' 2>/dev/null")
set_tests_properties(sec_make_pki PROPERTIES TIMEOUT 120 FIXTURES_SETUP sec_pki)

foreach(t credentials roles intruders fastdds capture)
  add_test(NAME sec_${t} COMMAND ${TRISHAKE_SH} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh)
  set_tests_properties(sec_${t} PROPERTIES
    TIMEOUT 120
    ENVIRONMENT "${env}"
    FIXTURES_REQUIRED sec_pki
    RESOURCE_LOCK trishake_dds)
endforeach()
