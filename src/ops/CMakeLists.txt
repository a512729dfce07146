add_library(topmod_ops STATIC
  params.cpp
  registry.cpp
  elementary.cpp
  primitives.cpp
  local_common.cpp
  basics.cpp
  extrude.cpp
  conical.cpp
  local_operators.cpp
)
target_link_libraries(topmod_ops PUBLIC topmod_dlfl)
topmod_warnings(topmod_ops)
