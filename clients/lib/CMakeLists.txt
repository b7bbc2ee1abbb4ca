# trishake_client: what every trishake command shares (exit statuses,
# profile options, CSV writer, summary, atomic output file).
add_library(trishake_client STATIC
  src/exit.c
  src/resend.c
  src/server_silence.c
  src/spec.c
  src/profile_args.c
  src/named_profiles.c
  src/csv.c
  src/monitor_print.c
  src/shortest.cpp
  src/csv_rows.cpp
  src/csv_writer.c
  src/sample_file.c
  src/hdf5_file.c
  src/hdf5_read.c
  src/summary_print.c
  src/tracking_print.c
  src/measured.c
  src/spectrum.c
  src/output.c
)
target_include_directories(trishake_client PUBLIC include PRIVATE src)
# gmtime_r under strict C11.
set_source_files_properties(src/monitor_print.c PROPERTIES COMPILE_DEFINITIONS _POSIX_C_SOURCE=200809L)
find_package(PkgConfig REQUIRED)
# HDF5 output (--format hdf5).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
# Shortest round-trip digits (shortest.hpp): Dragonbox, header-only
# (Debian libdragonbox-dev).
find_package(dragonbox REQUIRED)
# The CSV writer's formatting worker (csv_writer.c).
find_package(Threads REQUIRED)
target_link_libraries(trishake_client PUBLIC trishake_model PRIVATE PkgConfig::HDF5 dragonbox::dragonbox
  Threads::Threads)

# trishake_client_records: the record options and their motion (records.h),
# and the gnuplot pictures of a played record. Separate from trishake_client
# so that commands without records need neither GSL nor gnuplot.
add_library(trishake_client_records STATIC
  src/record_args.c
  src/record_motion.c
  src/plot.c
  src/plot_data.c
  src/plot_script.c
  src/plot_measured.c
)
target_include_directories(trishake_client_records PUBLIC include PRIVATE src)
target_link_libraries(trishake_client_records PUBLIC trishake_client trishake_records)
# posix_spawn, mkdtemp, waitpid under strict C11.
set_source_files_properties(src/plot.c PROPERTIES COMPILE_DEFINITIONS _POSIX_C_SOURCE=200809L)

# bench-output: the sample writers' speed (README.md, "Output files").
add_executable(bench-output bench/bench_output.c)
target_link_libraries(bench-output PRIVATE trishake_client trishake_model)
# The converter alone, against the std::to_chars it replaced (internals).
target_include_directories(bench-output PRIVATE src)
