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

# Warnings for the project's own targets; third-party headers come in as SYSTEM.
function(topmod_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow)
  if(TOPMOD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One static library per layer; a layer links only the layers below it.
add_subdirectory(src/dlfl)
add_subdirectory(src/io)
add_subdirectory(src/image)  # above io (its file reading and writing), below texture and render
add_subdirectory(src/ops)
foreach(layer remesh highgenus texture render app doc cli gui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/CMakeLists.txt)
    add_subdirectory(src/${layer})
  endif()
endforeach()

if(TOPMOD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOPMOD_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
