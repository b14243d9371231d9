# Unit tests of the compiler phases (GoogleTest) and golden-file tests of the vmtc dumps.
add_executable(compiler_tests
  diagnostics_test.cpp
  symbolic_test.cpp
  matching_test.cpp
  parser_test.cpp
  differentiate_test.cpp
  diagnostic_codes_test.cpp
)
target_link_libraries(compiler_tests PRIVATE vmtfrontend GTest::gtest_main)
# diagnostic_codes_test reads the compiler's sources and docs/language.md.
target_compile_definitions(compiler_tests PRIVATE VMT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(compiler_tests)
