# Tests of src/remesh, one file per header; add new test files to this list.
topmod_test(remesh_tests
  SOURCES
    dual_test.cpp
  LIBS topmod_remesh
)
