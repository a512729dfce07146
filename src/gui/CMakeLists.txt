# topmod: the FLTK modeler. The only layer that sees FLTK; it links libGL (through
# FLTK's GL window), never OSMesa.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_program(FLTK_CONFIG fltk-config REQUIRED)
execute_process(COMMAND ${FLTK_CONFIG} --use-gl --ldflags OUTPUT_VARIABLE FLTK_LDFLAGS OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${FLTK_CONFIG} --includedir OUTPUT_VARIABLE FLTK_INCLUDE OUTPUT_STRIP_TRAILING_WHITESPACE)
separate_arguments(FLTK_LDFLAGS)

# The GUI's text handling that needs no FLTK (drop parsing), unit-tested on its own.
add_library(topmod_gui_text STATIC drop.cpp)
target_include_directories(topmod_gui_text PUBLIC ${PROJECT_SOURCE_DIR}/src)
topmod_warnings(topmod_gui_text)

add_executable(topmod
  main.cpp
  main_window.cpp
  menus.cpp
  tool_panel.cpp
  file_actions.cpp
  preferences.cpp
  dialogs.cpp
  viewport.cpp
)
target_include_directories(topmod SYSTEM PRIVATE ${FLTK_INCLUDE})
target_link_libraries(topmod PRIVATE topmod_doc topmod_render topmod_gui_text ${FLTK_LDFLAGS} OpenGL::GL)
set_target_properties(topmod PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
topmod_warnings(topmod)
