# The drop parsing of the modeler (GUI-free), as a unit test.
if(TARGET topmod_gui_text)
  topmod_test(gui_text_tests SOURCES drop_test.cpp LIBS topmod_gui_text)
endif()

# The modeler itself under Xvfb, driven by xdotool: one script per scenario, each with its
# own X server and HOME. Skipped (exit 77) only when Xvfb, xdotool or ImageMagick is missing.
if(TARGET topmod AND TARGET topmod-cli)
  foreach(scenario scenario save_as autosave cancel preferences vertex_drag)
    if(scenario STREQUAL "scenario")
      set(test_name gui_scenario)
    else()
      set(test_name gui_${scenario})
    endif()
    add_test(NAME ${test_name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${scenario}.sh $<TARGET_FILE:topmod> $<TARGET_FILE:topmod-cli>)
    set_tests_properties(${test_name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS gui)
  endforeach()
endif()
