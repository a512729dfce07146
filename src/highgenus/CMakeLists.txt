# High-genus tools (docs/operators.md section 5): handles, tori, rinds, wireframes,
# columns, Sierpinski and Menger constructions, multi-face handles.
add_library(topmod_highgenus STATIC
  detail.cpp
  handles.cpp
  menger.cpp
  multi_face_handle.cpp
  register.cpp
  rind.cpp
  sierpinski.cpp
  torus.cpp
  wireframe.cpp
)
target_link_libraries(topmod_highgenus PUBLIC topmod_ops)
if(TARGET topmod_remesh)
  target_link_libraries(topmod_highgenus PUBLIC topmod_remesh)
  target_compile_definitions(topmod_highgenus PUBLIC TOPMOD_HAVE_REMESH=1)
endif()
topmod_warnings(topmod_highgenus)
