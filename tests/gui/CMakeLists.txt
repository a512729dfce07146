# The modeler itself under Xvfb, driven by xdotool (tests/gui/scenario.sh). Skipped
# (exit 77) only when Xvfb, xdotool or ImageMagick is missing.
if(TARGET topmod AND TARGET topmod-cli)
  add_test(NAME gui_scenario
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenario.sh $<TARGET_FILE:topmod> $<TARGET_FILE:topmod-cli>)
  set_tests_properties(gui_scenario PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
