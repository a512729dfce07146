# topmod-cli run as a program (its path comes from TOPMOD_BINARY_DIR); linked with
# topmod_app only to compare --list-ops with the registry.
topmod_test(cli_tests SOURCES cli_test.cpp LIBS topmod_app)
add_dependencies(cli_tests topmod-cli)
# Every operator's parameters declared completely (the full table of src/app).
topmod_test(declaration_tests SOURCES declarations_test.cpp LIBS topmod_app)
# Every operator's label against a table written by hand, the Remeshing groups, File > New.
topmod_test(label_tests SOURCES labels_test.cpp LIBS topmod_app)
