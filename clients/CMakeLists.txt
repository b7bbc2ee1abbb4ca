# Clients: the shared client library and the `trishake` command.
add_subdirectory(lib)
add_subdirectory(trishake)
# The DDS client pieces (written separately) only when DDS is built.
if(TRISHAKE_DDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
# ---- Fast DDS client (trishake-fastdds, issue 4) ------------------------
if(TRISHAKE_DDS)
  add_subdirectory(fastdds)
endif()
# ---- end of Fast DDS client ---------------------------------------------
# ---- trishake-web, the lab's monitoring page (issue 15) ------------------
if(TRISHAKE_DDS AND TRISHAKE_WEB)
  add_subdirectory(web)
endif()
