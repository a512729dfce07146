# High-genus tools (docs/operators.md section 5): handles, tori, rinds, wireframes,
# columns, Sierpinski and Menger constructions, multi-face handles.
add_library(topmod_highgenus STATIC
  closest_edge.cpp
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
topmod_warnings(topmod_highgenus)
