topmod_test(dlfl_tests SOURCES mesh_test.cpp LIBS topmod_dlfl)
