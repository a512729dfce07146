# Images (RGBA8) for the renderer and for texturing: reading through stb_image, PNG and
# JPEG writing through stb_image_write, both compiled here once (image.cpp). A layer of
# its own above src/io, whose file reading and atomic writing it uses; no GL, no FLTK.
find_path(TOPMOD_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

add_library(topmod_image STATIC image.cpp)
target_link_libraries(topmod_image PUBLIC topmod_dlfl PRIVATE topmod_io)
target_include_directories(topmod_image SYSTEM PRIVATE ${TOPMOD_STB_INCLUDE_DIR})
topmod_warnings(topmod_image)
