topmod_test(io_tests
  SOURCES io_test_util.cpp obj_io_test.cpp off_io_test.cpp dlfl_io_test.cpp assets_test.cpp file_io_test.cpp
          number_text_test.cpp robustness_test.cpp
  LIBS topmod_io)
