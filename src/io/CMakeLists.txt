add_library(topmod_io STATIC
  mesh_io.cpp
  obj_io.cpp
  off_io.cpp
  dlfl_io.cpp
  polygon_source.cpp
  text_scan.cpp
  write_common.cpp
)
target_link_libraries(topmod_io PUBLIC topmod_dlfl)
topmod_warnings(topmod_io)
