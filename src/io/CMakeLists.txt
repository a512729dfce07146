add_library(topmod_io STATIC
  mesh_io.cpp
  obj_io.cpp
  off_io.cpp
  dlfl_io.cpp
  polygon_source.cpp
  text_scan.cpp
  write_common.cpp
  # Export formats (io/export.h).
  gltf_io.cpp
  stl_io.cpp
  ply_io.cpp
  mtl_io.cpp
)
target_link_libraries(topmod_io PUBLIC topmod_dlfl)
find_package(TinyGLTF REQUIRED)
target_link_libraries(topmod_io PRIVATE TinyGLTF::TinyGLTF)
topmod_warnings(topmod_io)
