# trishake-web: the lab's monitoring page (README.md, "Web monitor"). C on
# libmicrohttpd and the DDS client library; the page's plots are uPlot from
# npm (package.json, installed by tools/dev setup into node_modules), copied
# with the page's own files to share/trishake/web beside bin/, in the build
# tree as in an installation.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MHD REQUIRED IMPORTED_TARGET libmicrohttpd)
# libcurl: its URL parser judges the Host header (src/host.h)
pkg_check_modules(CURL REQUIRED IMPORTED_TARGET libcurl)
add_executable(trishake-web src/main.c src/lab.c src/http.c src/host.c src/abort.c
  src/api_abort.c)
target_link_libraries(trishake-web PRIVATE trishake_ddsclient PkgConfig::MHD PkgConfig::CURL)
target_compile_definitions(trishake-web PRIVATE TRISHAKE_VERSION="${PROJECT_VERSION}" _POSIX_C_SOURCE=200809L)
install(TARGETS trishake-web RUNTIME DESTINATION bin)

set(TSWEB_UPLOT ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/uplot/dist)
if(NOT EXISTS ${TSWEB_UPLOT}/uPlot.iife.min.js)
  message(FATAL_ERROR "trishake-web: uPlot is missing (${TSWEB_UPLOT}): run tools/dev setup "
    "(npm ci in clients/web), or configure with -DTRISHAKE_WEB=OFF")
endif()
set(TSWEB_ASSETS_OUT ${CMAKE_BINARY_DIR}/share/trishake/web)
set(TSWEB_ASSET_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/index.html
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/app.js
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/style.css
  ${TSWEB_UPLOT}/uPlot.iife.min.js
  ${TSWEB_UPLOT}/uPlot.min.css)
set(TSWEB_ASSETS_BUILT "")
foreach(f ${TSWEB_ASSET_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${TSWEB_ASSETS_OUT}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${TSWEB_ASSETS_OUT}/${name}
    DEPENDS ${f} VERBATIM)
  list(APPEND TSWEB_ASSETS_BUILT ${TSWEB_ASSETS_OUT}/${name})
endforeach()
add_custom_target(trishake-web-assets ALL DEPENDS ${TSWEB_ASSETS_BUILT})
add_dependencies(trishake-web trishake-web-assets)
install(FILES ${TSWEB_ASSET_FILES} DESTINATION share/trishake/web)
