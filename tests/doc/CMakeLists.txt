# Tests of src/doc: document, undo history, selection operations.
topmod_test(doc_tests
  SOURCES
    document_test.cpp
    selection_test.cpp
    tool_session_test.cpp
  LIBS topmod_doc)
