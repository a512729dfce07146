# topmod: the FLTK modeler. The only layer that sees FLTK; it links libGL (through
# FLTK's GL window), never OSMesa.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_program(FLTK_CONFIG fltk-config REQUIRED)
execute_process(COMMAND ${FLTK_CONFIG} --use-gl --ldflags OUTPUT_VARIABLE FLTK_LDFLAGS OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${FLTK_CONFIG} --includedir OUTPUT_VARIABLE FLTK_INCLUDE OUTPUT_STRIP_TRAILING_WHITESPACE)
separate_arguments(FLTK_LDFLAGS)

add_executable(topmod
  main.cpp
  main_window.cpp
  viewport.cpp
)
target_include_directories(topmod SYSTEM PRIVATE ${FLTK_INCLUDE})
target_link_libraries(topmod PRIVATE topmod_doc topmod_render ${FLTK_LDFLAGS} OpenGL::GL)
set_target_properties(topmod PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
topmod_warnings(topmod)
