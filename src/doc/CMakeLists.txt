# The document layer: mesh + selection + undo history + files, GUI-free.
add_library(topmod_doc STATIC
  selection.cpp
  document.cpp
  tool_session.cpp
)
if(TARGET topmod_app)
  target_link_libraries(topmod_doc PUBLIC topmod_app)
else()
  target_link_libraries(topmod_doc PUBLIC topmod_ops topmod_io)
endif()
topmod_warnings(topmod_doc)
