# Tests of src/texture, one file per header, plus the end-to-end seam measurement and
# topmod-cli's texturing output.
# remesh: texture_test_util.cpp's Catmull-Clark meshes.
set(TEXTURE_TEST_LIBS topmod_texture topmod_io topmod_remesh topmod_app)
topmod_test(texture_tests
  SOURCES
    texture_test_util.cpp
    tile_texture_test.cpp
    synthesis_test.cpp
    seam_test.cpp
    texture_operators_test.cpp
  LIBS ${TEXTURE_TEST_LIBS})
topmod_test(texture_cli_tests SOURCES texture_test_util.cpp texture_cli_test.cpp LIBS ${TEXTURE_TEST_LIBS})
add_dependencies(texture_cli_tests topmod-cli)
find_program(TOPMOD_ASSIMP_PROGRAM assimp)
find_program(TOPMOD_NODE_PROGRAM node)
target_compile_definitions(texture_cli_tests PRIVATE TOPMOD_CLI="$<TARGET_FILE:topmod-cli>"
                                                     TOPMOD_ASSIMP="${TOPMOD_ASSIMP_PROGRAM}"
                                                     TOPMOD_NODE="${TOPMOD_NODE_PROGRAM}"
                                                     TOPMOD_GLTF_VALIDATE_JS="${PROJECT_SOURCE_DIR}/tests/io/validate_gltf.js")
