rrsim_add_test(export_tests
  SOURCES
    atomic_file_test.cpp
  LIBS rrsim::export)
