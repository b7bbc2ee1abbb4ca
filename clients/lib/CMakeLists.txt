# trishake_client: what every trishake command shares (exit statuses,
# profile options, CSV writer, summary, atomic output file).
add_library(trishake_client STATIC
  src/exit.c
  src/spec.c
  src/profile_args.c
  src/named_profiles.c
  src/csv.c
  src/summary_print.c
  src/output.c
)
target_include_directories(trishake_client PUBLIC include PRIVATE src)
target_link_libraries(trishake_client PUBLIC trishake_model)
