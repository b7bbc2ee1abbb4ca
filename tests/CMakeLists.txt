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

set(areas model io cli records records-cli fuzz)
if(TRISHAKE_DDS)
  list(APPEND areas dds fastdds security service lab load faults)
endif()
foreach(area ${areas})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
