# The dynamics model: pure C11, no DDS, no I/O, no globals, no allocation.
add_library(trishake_model STATIC
  src/errors.c
  src/robot.c
  src/mat3.c
  src/posture.c
  src/rates.c
  src/dynamics.c
  src/forward.c
  src/profile.c
  src/sample.c
  src/summary.c
)
target_include_directories(trishake_model PUBLIC include)
target_link_libraries(trishake_model PUBLIC m)
set_target_properties(trishake_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(bench-model bench/bench_model.c)
target_link_libraries(bench-model PRIVATE trishake_model)
