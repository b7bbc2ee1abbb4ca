foreach(t reference_posture displacement_roundtrip jacobians_fd dynamics_routes
          forward_dynamics ramp profile_input block_walk limits robot_validate
          ramp_end ramp_min aliasing step_limits summary_merge stop kernel kernel_blocks
          kernel_columns)
  tsk_add_unit_test(model_${t} test_${t}.c trishake_model)
endforeach()

# The portable kernel (SSE2 / scalar) held to the same rules.
foreach(t kernel kernel_blocks kernel_columns block_walk step_limits ramp_end stop)
  tsk_add_unit_test(model_${t}_portable test_${t}.c trishake_model_portable)
endforeach()

# SLEEF's sincos, the kernel's, pinned for each kernel.
foreach(v main portable)
  if(v STREQUAL "main")
    set(name model_sincos_pinned)
    set(lib trishake_model)
    set(kernel ${TRISHAKE_KERNEL})
  else()
    set(name model_sincos_pinned_portable)
    set(lib trishake_model_portable)
    set(kernel ${TSK_KERNEL_PORTABLE})
  endif()
  tsk_add_unit_test(${name} test_sincos_pinned.c ${lib} PkgConfig::SLEEF)
  string(TOUPPER ${kernel} k)
  target_compile_definitions(${name} PRIVATE TSK_TEST_KERNEL_${k} TSK_TEST_KERNEL_NAME="${kernel}")
  if(kernel STREQUAL "avx2")
    target_compile_options(${name} PRIVATE -mavx2 -mfma)
  endif()
endforeach()
