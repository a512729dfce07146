add_library(topmod_dlfl STATIC
  mesh.cpp
  change_log.cpp
  builder.cpp
  validate.cpp
  stats.cpp
  geometry.cpp
  mesh_delta.cpp
  memory.cpp
)
target_include_directories(topmod_dlfl PUBLIC ${PROJECT_SOURCE_DIR}/src)
topmod_warnings(topmod_dlfl)
