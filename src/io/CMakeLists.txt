add_library(topmod_io STATIC
  io_placeholder.cpp
)
target_link_libraries(topmod_io PUBLIC topmod_dlfl)
topmod_warnings(topmod_io)
