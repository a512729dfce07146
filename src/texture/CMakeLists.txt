# Texturing (operators.md section 6): tile-texture, random-texture-coordinates and the
# tile atlas synthesis (its images: src/image).

add_library(topmod_texture STATIC
  tile_texture.cpp
  synthesis.cpp
  texture_operators.cpp
  cli_texture.cpp
)
target_link_libraries(topmod_texture PUBLIC topmod_ops topmod_io topmod_image)
topmod_warnings(topmod_texture)
