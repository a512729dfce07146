# The drop parsing of the modeler (GUI-free), as a unit test.
topmod_test(gui_text_tests SOURCES drop_test.cpp LIBS topmod_gui_text)

# The modeler itself under Xvfb, driven by xdotool: one script per scenario, each with its
# own X server and HOME. Skipped (exit 77) only when Xvfb, xdotool or ImageMagick is missing.
foreach(scenario scenario save_as autosave autosave_segv cancel preferences vertex_drag student rind_typed
                repeat_last export_options remeshing_menu delete_edge_click)
  if(scenario STREQUAL "scenario")
    set(test_name gui_scenario)
  else()
    set(test_name gui_${scenario})
  endif()
  add_test(NAME ${test_name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${scenario}.sh $<TARGET_FILE:topmod> $<TARGET_FILE:topmod-cli>)
  set_tests_properties(${test_name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS gui RUN_SERIAL TRUE)
endforeach()

# Drag and drop end to end: a small XDND source (xdotool cannot drop) drops URIs on the
# window. Needs Xlib, which FLTK links anyway (so it is there wherever the modeler builds).
find_package(X11 REQUIRED)
add_executable(xdnd_drop xdnd_drop.c)
target_include_directories(xdnd_drop SYSTEM PRIVATE ${X11_INCLUDE_DIR})
target_link_libraries(xdnd_drop PRIVATE ${X11_LIBRARIES})
add_dependencies(topmod xdnd_drop)
add_test(NAME gui_drop
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/drop.sh $<TARGET_FILE:topmod> $<TARGET_FILE:topmod-cli> $<TARGET_FILE:xdnd_drop>)
set_tests_properties(gui_drop PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS gui RUN_SERIAL TRUE)
