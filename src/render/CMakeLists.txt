# The renderer: camera math, picking, the GL 3.3 core drawing code (images: src/image).
# It calls OpenGL but links no GL library itself: the executable chooses libGL (on
# screen, through FLTK) or libOSMesa (off screen, topmod_render_offscreen), never both,
# since both export the gl* entry points.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

add_library(topmod_render STATIC
  camera.cpp
  picking.cpp
  draw_data.cpp
  renderer.cpp
  texture_image.cpp
  labels.cpp
  label_layer.cpp
  gl_program.cpp
)
target_link_libraries(topmod_render PUBLIC topmod_dlfl topmod_image)
target_include_directories(topmod_render SYSTEM PUBLIC ${GLM_INCLUDE_DIR})
target_compile_definitions(topmod_render PUBLIC GL_GLEXT_PROTOTYPES=1)
topmod_warnings(topmod_render)

add_library(topmod_render_offscreen STATIC offscreen.cpp)
target_link_libraries(topmod_render_offscreen PUBLIC topmod_render PkgConfig::OSMESA)
topmod_warnings(topmod_render_offscreen)
