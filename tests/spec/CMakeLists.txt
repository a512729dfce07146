# docs/operators.md against the tree: every section the code cites is one of its headings.
topmod_test(spec_tests SOURCES spec_sections_test.cpp)
target_compile_definitions(spec_tests PRIVATE TOPMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
