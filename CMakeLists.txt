cmake_minimum_required(VERSION 3.16)
project(trishake VERSION 0.1.0 LANGUAGES C CXX)

# One tree, one build: every program lands in build/bin/.
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(TRISHAKE_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(TRISHAKE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRISHAKE_DDS "Build the DDS daemon and clients (needs Cyclone DDS)" OFF)

set(TRISHAKE_WARNINGS -Wall -Wextra -Wshadow -Wformat=2 -Wvla)
if(TRISHAKE_WERROR)
  list(APPEND TRISHAKE_WARNINGS -Werror)
endif()
add_compile_options("$<$<COMPILE_LANGUAGE:C>:${TRISHAKE_WARNINGS};-Wstrict-prototypes>")
add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${TRISHAKE_WARNINGS}>")

if(TRISHAKE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(CTest)

add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(records)
add_subdirectory(clients)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
