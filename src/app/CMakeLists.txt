# The application layer: what the front ends (topmod-cli, the GUI) share above the
# operator families, starting with the one table of every operator.
add_library(topmod_app STATIC
  operator_table.cpp
)
target_link_libraries(topmod_app PUBLIC topmod_ops topmod_io topmod_remesh topmod_highgenus topmod_texture)
topmod_warnings(topmod_app)
