# Unit tests of the compiler phases (GoogleTest) and golden-file tests of the vmtc dumps.
add_executable(compiler_tests
  diagnostics_test.cpp
  symbolic_test.cpp
  matching_test.cpp
  parser_test.cpp
  differentiate_test.cpp
)
target_link_libraries(compiler_tests PRIVATE vmtfrontend GTest::gtest_main)
gtest_discover_tests(compiler_tests)
