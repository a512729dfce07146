cmake_minimum_required(VERSION 3.20)
project(TopMod VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TOPMOD_WERROR "Treat warnings in TopMod's own code as errors" OFF)
option(TOPMOD_BUILD_TESTS "Build the tests" ON)
option(TOPMOD_BUILD_BENCH "Build the benchmarks" ON)
option(TOPMOD_BUILD_GUI "Build the FLTK modeler" ON)
# Sanitizers for the whole tree (clang or GCC), e.g. -DTOPMOD_SANITIZE=address,undefined.
set(TOPMOD_SANITIZE "" CACHE STRING "Sanitizers to build every target with (empty: none)")
# libFuzzer targets in tests/fuzz (clang only); the libraries get coverage instrumentation.
option(TOPMOD_FUZZ "Build the libFuzzer targets (clang)" OFF)

if(TOPMOD_SANITIZE)
  add_compile_options(-fsanitize=${TOPMOD_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TOPMOD_SANITIZE})
endif()
if(TOPMOD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings for the project's own targets; third-party headers come in as SYSTEM.
function(topmod_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow)
  if(TOPMOD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One static library per layer; a layer links only the layers below it.
foreach(layer dlfl io image ops remesh highgenus texture render app doc cli gui)
  if(layer STREQUAL "gui" AND NOT TOPMOD_BUILD_GUI)
    continue()
  endif()
  add_subdirectory(src/${layer})
endforeach()

if(TOPMOD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOPMOD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TOPMOD_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# cmake --install and cpack -G DEB (packaging/README.md).
include(packaging/Packaging.cmake)
