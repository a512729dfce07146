# Texturing (operators.md section 6): tile-texture, random-texture-coordinates and the
# tile atlas synthesis, with image reading and writing through stb (compiled into
# image.cpp with static linkage).
find_path(TOPMOD_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

add_library(topmod_texture STATIC
  tile_texture.cpp
  synthesis.cpp
  image.cpp
  texture_operators.cpp
  cli_texture.cpp
)
target_link_libraries(topmod_texture PUBLIC topmod_ops topmod_io)
target_include_directories(topmod_texture SYSTEM PRIVATE ${TOPMOD_STB_INCLUDE_DIR})
topmod_warnings(topmod_texture)
