# Tests of src/image: reading, PNG and JPEG writing.
topmod_test(image_tests SOURCES image_test.cpp LIBS topmod_image topmod_io)
