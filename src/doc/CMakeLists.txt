# The document layer: mesh + selection + undo history + files, GUI-free.
add_library(topmod_doc STATIC
  selection.cpp
  document.cpp
  tool_session.cpp
)
target_link_libraries(topmod_doc PUBLIC topmod_app)
topmod_warnings(topmod_doc)
