# trishake_io: robot files (JSON, read with jansson) and the typed JSON field
# helpers that every JSON reader in the tree (robot files, the daemon's
# config) shares, so that all of them report errors the same way.
find_package(PkgConfig REQUIRED)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)

add_library(trishake_io STATIC
  src/errors.c
  src/json_load.c
  src/json_fields.c
  src/robot_read.c
  src/robot_write.c
)
target_include_directories(trishake_io PUBLIC include PRIVATE src)
# jansson is PUBLIC: io_json.h takes json_t, so its users include jansson.h.
target_link_libraries(trishake_io PUBLIC trishake_model PkgConfig::JANSSON)
set_target_properties(trishake_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

# io/robots/ holds the robot files shipped with trishake (the paper's robot).
install(FILES robots/paper-3prr.json DESTINATION share/trishake/robots)
