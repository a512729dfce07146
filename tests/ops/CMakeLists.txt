# Tests of src/ops, one file per header.
topmod_test(ops_tests
  SOURCES
    elementary_test.cpp
    primitives_test.cpp
    basics_test.cpp
    extrude_test.cpp
    conical_test.cpp
    params_test.cpp
  LIBS topmod_ops)
