cmake_minimum_required(VERSION 3.25)
project(NetReyes VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(NETREYES_BUILD_TESTS "Build the test suite" ON)
# The suite builds the libFuzzer targets with clang in a project of their own
# (tests/fuzz) and runs each for NETREYES_FUZZ_SECONDS.
option(NETREYES_FUZZ "Build and run the libFuzzer targets in the test suite (needs clang)" ON)
set(NETREYES_FUZZ_SECONDS 30 CACHE STRING "How long the suite runs each fuzz target")

find_package(PkgConfig REQUIRED)
# OpenImageIO 2.4's CMake config names a missing OpenCV include dir; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 QUIET)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# The programs list libstdc++, libm and libc first among the libraries they
# need: the dynamic linker looks each symbol up library by library in that
# order, and nearly every symbol any library needs is in one of these three.
# A start-up of reyes-dispatch runs 14% fewer instructions (ZeroMQ's twelve
# libraries, searched first otherwise, hold almost none of them).
function(reyes_program target)
  target_link_options(${target} BEFORE PRIVATE "LINKER:--push-state,--no-as-needed" -l:libstdc++.so.6
                      -l:libm.so.6 -l:libc.so.6 "LINKER:--pop-state")
endfunction()

add_subdirectory(core)
add_subdirectory(reyes)
# The Shading Language compiler and the standard shaders it compiles.
add_subdirectory(slc)
add_subdirectory(shaders)
# The render farm: wire messages, shared transport, server, dispatcher.
add_subdirectory(proto)
add_subdirectory(farm)
add_subdirectory(server)
add_subdirectory(dispatcher)

if(NETREYES_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
