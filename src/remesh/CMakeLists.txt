# Whole-mesh remeshing and subdivision schemes (operators.md section 4).
# One source file per family; add new families to this list.
add_library(topmod_remesh STATIC
  remesh_common.cpp
  dual.cpp
)
target_link_libraries(topmod_remesh PUBLIC topmod_ops)
topmod_warnings(topmod_remesh)
