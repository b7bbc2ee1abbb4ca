# The client library (unit tests) and the trishake command (end to end:
# the real binary run by posix_spawn from cmocka tests, see cli_run.h).
foreach(t spec profile_args csv csv_roundtrip csv_rfc4180 summary output detectors monitor_print
    tracking_print measured spectrum)
  tsk_add_unit_test(cli_${t} test_${t}.c trishake_client)
endforeach()

# The converter against std::to_chars (internals: the library's src/).
tsk_add_unit_test(cli_shortest test_shortest.c trishake_client m)
target_include_directories(cli_shortest PRIVATE ${PROJECT_SOURCE_DIR}/clients/lib/src)

# The two-thread CSV writer against the one-thread one (internals too).
tsk_add_unit_test(cli_csv_writer test_csv_writer.c trishake_client)
target_include_directories(cli_csv_writer PRIVATE ${PROJECT_SOURCE_DIR}/clients/lib/src)

add_library(cli_test_run STATIC cli_run.c)
target_compile_definitions(cli_test_run PUBLIC TRISHAKE_BIN="$<TARGET_FILE:trishake>")
target_include_directories(cli_test_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cli_test_run PUBLIC PkgConfig::CMOCKA)

foreach(t predict_csv predict_errors predict_limit predict_workspace predict_sampling main robot_cmd
          dds_usage)
  tsk_add_unit_test(cli_${t} test_${t}.c cli_test_run trishake_client trishake_io trishake_model m)
  add_dependencies(cli_${t} trishake)
  target_compile_definitions(cli_${t} PRIVATE
    TSC_TEST_VERSION="${PROJECT_VERSION}"
    TSC_TEST_PAPER_ROBOT="${PROJECT_SOURCE_DIR}/io/robots/paper-3prr.json")
endforeach()

# --format hdf5 read back with the HDF5 library.
pkg_check_modules(TSC_TEST_HDF5 REQUIRED IMPORTED_TARGET hdf5)
tsk_add_unit_test(cli_predict_hdf5 test_predict_hdf5.c cli_test_run PkgConfig::TSC_TEST_HDF5)
add_dependencies(cli_predict_hdf5 trishake)
target_compile_definitions(cli_predict_hdf5 PRIVATE TSC_TEST_VERSION="${PROJECT_VERSION}")
# The measured output as HDF5 against its CSV, read back with the library.
tsk_add_unit_test(cli_measured_hdf5 test_measured_hdf5.c trishake_client m
                  PkgConfig::TSC_TEST_HDF5)

# Shell tests of the output files (no DDS): other tools read the HDF5, an
# interrupted predict keeps FILE.partial, a full disk (a tmpfs in a mount
# namespace) leaves nothing that looks complete.
tsk_add_shell_tests(cli LOCK NONE NAMES hdf5_readers predict_partial output_full_disk)
set_tests_properties(cli_output_full_disk PROPERTIES SKIP_RETURN_CODE 77)

# The README's marked examples against the program's output.
tsk_add_shell_tests(cli LOCK NONE ENV "TRISHAKE_SOURCE=${PROJECT_SOURCE_DIR}" "TRISHAKE_VERSION=${PROJECT_VERSION}"
  NAMES readme_examples versions)
