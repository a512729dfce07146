# Tests of src/highgenus, one file per header; remesh for the subdivision checks of
# hg_support.cpp.
topmod_test(highgenus_tests
  SOURCES
    hg_support.cpp
    handles_test.cpp
    torus_test.cpp
    rind_test.cpp
    wireframe_test.cpp
    sierpinski_test.cpp
    menger_test.cpp
    multi_face_handle_test.cpp
    closest_edge_test.cpp
    register_test.cpp
    params_test.cpp
  LIBS topmod_highgenus topmod_io topmod_remesh)
target_compile_definitions(highgenus_tests PRIVATE TOPMOD_ORIGINAL_ASSETS="${PROJECT_SOURCE_DIR}/assets/topmod")
