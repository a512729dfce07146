topmod_test(dlfl_tests
  SOURCES
    mesh_test.cpp
    random_sequence_test.cpp
    paper_examples_test.cpp
    builder_test.cpp
    mesh_delta_test.cpp
    validate_test.cpp
    geometry_test.cpp
  LIBS topmod_dlfl)

# The process-wide memory policy gets a program of its own.
topmod_test(dlfl_memory_tests
  SOURCES
    memory_test.cpp
  LIBS topmod_dlfl)

# RecordArray's allocator advice is checked on fresh memory, so it too runs alone.
topmod_test(dlfl_record_array_tests
  SOURCES
    record_array_test.cpp
  LIBS topmod_dlfl)
