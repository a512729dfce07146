# Whole-mesh remeshing and subdivision schemes (operators.md section 4).
# One source file per family; add new files to this list (one per line).
add_library(topmod_remesh STATIC
  remesh_common.cpp
  holes.cpp
  dual.cpp
  dense_mesh.cpp
  conversion_kit.cpp
  conversion.cpp
  preservation.cpp
  misc_schemes.cpp
  conversion_registry.cpp
  subdivision.cpp
  face_copy.cpp
  truncation.cpp
  triangulation.cpp
  remesh_operators.cpp
  scheme_registry.cpp
  step_progress.cpp
  step_threads.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(topmod_remesh PUBLIC topmod_ops Threads::Threads)  # two-thread steps
topmod_warnings(topmod_remesh)
