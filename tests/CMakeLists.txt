find_package(GTest REQUIRED)
include(GoogleTest)

# Assets the tests read live in the project's assets/ folder.
set(TOPMOD_ASSETS_DIR ${PROJECT_SOURCE_DIR}/assets)

# topmod_test(NAME SOURCES... LIBS libs...)
function(topmod_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} topmod_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TOPMOD_ASSETS_DIR="${TOPMOD_ASSETS_DIR}"
                                             TOPMOD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  topmod_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_library(topmod_test_support STATIC support/mesh_fixtures.cpp)
target_link_libraries(topmod_test_support PUBLIC topmod_dlfl GTest::gtest)
target_include_directories(topmod_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(topmod_test_support PRIVATE TOPMOD_ASSETS_DIR="${TOPMOD_ASSETS_DIR}")
topmod_warnings(topmod_test_support)

# One subfolder per layer, mirroring src/.
foreach(layer dlfl io image ops remesh highgenus texture render doc cli gui spec)
  if(layer STREQUAL "gui" AND NOT TOPMOD_BUILD_GUI)
    continue()
  endif()
  add_subdirectory(${layer})
endforeach()

# The Debian package (cpack -G DEB) unpacked and run; needs Xvfb for the modeler.
if(TOPMOD_BUILD_GUI)
  add_test(NAME package_deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/package.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(package_deb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS gui RUN_SERIAL TRUE)
endif()

# Every topmod-cli line of docs/tutorial.md, with the counts its text states (Debian's
# Python: the test uses only its standard library).
add_test(NAME docs_tutorial COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/tutorial_test.py
                                    $<TARGET_FILE:topmod-cli> ${PROJECT_SOURCE_DIR}/docs)
set_tests_properties(docs_tutorial PROPERTIES TIMEOUT 300)
