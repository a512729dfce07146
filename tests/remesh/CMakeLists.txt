# Tests of src/remesh, one file per header; add new test files to this list.
topmod_test(remesh_tests
  SOURCES
    dual_test.cpp
    schemes_test.cpp
    subdivision_test.cpp
    point_sphere_test.cpp
    scheme_registry_test.cpp
    step_progress_test.cpp
  LIBS topmod_remesh topmod_io
)

# Conversion, preservation and miscellaneous stellation schemes.
topmod_test(remesh_conversion_tests
  SOURCES
    conversion_kit_test.cpp
    conversion_test.cpp
    preservation_test.cpp
    misc_schemes_test.cpp
    conversion_registry_test.cpp
  LIBS topmod_remesh
)

# The threaded passes alone, small enough for the ThreadSanitizer stage of scripts/run_tests.sh.
topmod_test(remesh_thread_tests SOURCES step_threads_test.cpp LIBS topmod_remesh)
