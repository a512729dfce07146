# Images (RGBA8) for the renderer and for texturing: reading through stb_image, PNG and
# JPEG writing through stb_image_write, both compiled here once (image.cpp). A layer of
# its own above src/io, whose file reading and atomic writing it uses; no GL, no FLTK.
find_path(TOPMOD_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

add_library(topmod_image STATIC image.cpp)
target_link_libraries(topmod_image PUBLIC topmod_dlfl PRIVATE topmod_io)
target_include_directories(topmod_image SYSTEM PRIVATE ${TOPMOD_STB_INCLUDE_DIR})
topmod_warnings(topmod_image)

# stb_image (Debian's libstb 0.0~git20220908) copies zero bytes from a null pointer when a
# PNG has an empty IDAT chunk (stbi__getn: memcpy(NULL, p, 0), undefined but harmless);
# UBSan's nonnull-attribute check would stop every sanitized run on such a file. Off for
# this file only, where stb is compiled (docs/reliability.md).
if(TOPMOD_SANITIZE MATCHES "undefined")
  set_source_files_properties(image.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=nonnull-attribute")
endif()
