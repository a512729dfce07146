topmod_test(io_tests
  SOURCES io_test_util.cpp obj_io_test.cpp off_io_test.cpp dlfl_io_test.cpp assets_test.cpp file_io_test.cpp
          number_text_test.cpp robustness_test.cpp obj_high_valence_test.cpp gltf_read_test.cpp
          materials_test.cpp
  LIBS topmod_io)

# Export formats (io/export.h), checked against outside readers: assimp, the Khronos
# glTF validator (node + tests/tools) and Blender, all installed by scripts/setup.sh; a test
# whose client is missing fails.
find_package(TinyGLTF REQUIRED)
find_program(TOPMOD_NODE_PROGRAM node)
find_program(TOPMOD_ASSIMP_PROGRAM assimp)
find_program(TOPMOD_BLENDER_PROGRAM blender)
topmod_test(io_export_tests
  SOURCES io_test_util.cpp export_obj_mtl_test.cpp export_gltf_test.cpp export_stl_test.cpp export_ply_test.cpp
          export_triangulation_test.cpp ply_read_test.cpp weld_test.cpp
  LIBS topmod_io TinyGLTF::TinyGLTF)
# The writers' computed normals, on meshes the operators made.
topmod_test(io_normals_tests
  SOURCES io_test_util.cpp export_normals_test.cpp
  LIBS topmod_io topmod_ops TinyGLTF::TinyGLTF)

target_compile_definitions(io_export_tests PRIVATE
  TOPMOD_NODE="${TOPMOD_NODE_PROGRAM}"
  TOPMOD_ASSIMP="${TOPMOD_ASSIMP_PROGRAM}"
  TOPMOD_BLENDER="${TOPMOD_BLENDER_PROGRAM}"
  TOPMOD_GLTF_VALIDATE_JS="${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js")

# A model Blender makes, through every format, the remeshers (topmod-cli) and back into Blender.
topmod_test(io_blender_formats_tests
  SOURCES io_test_util.cpp blender_formats_test.cpp
  LIBS topmod_io)
target_compile_definitions(io_blender_formats_tests PRIVATE TOPMOD_BLENDER="${TOPMOD_BLENDER_PROGRAM}"
  TOPMOD_ASSIMP="${TOPMOD_ASSIMP_PROGRAM}" TOPMOD_NODE="${TOPMOD_NODE_PROGRAM}"
  TOPMOD_GLTF_VALIDATE_JS="${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js")
if(TARGET topmod-cli)
  add_dependencies(io_blender_formats_tests topmod-cli)
endif()

# Saves killed mid-write or cut by a file-size limit leave the old file or the new one whole.
if(TARGET topmod-cli)
  add_test(NAME io_crash_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/crash_safety.sh $<TARGET_FILE:topmod-cli> 200)
  set_tests_properties(io_crash_safety PROPERTIES TIMEOUT 900 LABELS slow RUN_SERIAL TRUE)
endif()

# Open meshes through every registered operator, and Catmull-Clark on open meshes against
# Blender's Subdivision Surface.
topmod_test(io_open_mesh_tests
  SOURCES io_test_util.cpp open_mesh_test.cpp
  LIBS topmod_app)
target_compile_definitions(io_open_mesh_tests PRIVATE
  TOPMOD_NODE="${TOPMOD_NODE_PROGRAM}"
  TOPMOD_ASSIMP="${TOPMOD_ASSIMP_PROGRAM}"
  TOPMOD_BLENDER="${TOPMOD_BLENDER_PROGRAM}"
  TOPMOD_GLTF_VALIDATE_JS="${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js")

# Blender's two-object scene with an image material through topmod-cli (as is,
# catmull-clark, doo-sabin) and imported by Blender again: names, materials, the image.
if(TARGET topmod-cli)
  add_test(NAME io_blender_materials
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender_materials.sh $<TARGET_FILE:topmod-cli> ${TOPMOD_BLENDER_PROGRAM})
  set_tests_properties(io_blender_materials PROPERTIES TIMEOUT 300)
endif()
