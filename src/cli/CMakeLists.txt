# topmod-cli: the registry's operators, headless. Built into the top of the build tree
# (build/topmod-cli), where docs/cli.md and the tests expect it.
add_executable(topmod-cli main.cpp)
find_package(Threads REQUIRED)
target_link_libraries(topmod-cli PRIVATE topmod_app Threads::Threads)  # --stats checks on a second thread
# --render: the off-screen renderer (OSMesa).
target_link_libraries(topmod-cli PRIVATE topmod_render_offscreen)
set_target_properties(topmod-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
topmod_warnings(topmod-cli)
