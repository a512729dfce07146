# Tests of src/texture, one file per header, plus the end-to-end seam measurement and
# topmod-cli's texturing output.
set(TEXTURE_TEST_LIBS topmod_texture topmod_io)
if(TARGET topmod_app)
  list(APPEND TEXTURE_TEST_LIBS topmod_app)
endif()
topmod_test(texture_tests
  SOURCES
    texture_test_util.cpp
    tile_texture_test.cpp
    synthesis_test.cpp
    image_test.cpp
    seam_test.cpp
    texture_operators_test.cpp
  LIBS ${TEXTURE_TEST_LIBS})
if(TARGET topmod_remesh)
  target_compile_definitions(texture_tests PRIVATE TOPMOD_HAVE_REMESH=1)
endif()
