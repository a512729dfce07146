# Whole-mesh remeshing and subdivision schemes (operators.md section 4).
# One source file per family; add new families to this list.
add_library(topmod_remesh STATIC
  remesh_common.cpp
  dual.cpp
  conversion_kit.cpp
  conversion.cpp
  preservation.cpp
  misc_schemes.cpp
  conversion_registry.cpp
)
target_link_libraries(topmod_remesh PUBLIC topmod_ops)
topmod_warnings(topmod_remesh)
