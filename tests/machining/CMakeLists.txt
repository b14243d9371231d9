add_executable(machining_tests
  CuttingToolTest.cpp
  SweptVolumeRemovalTest.cpp
  DexelWorkpieceTest.cpp
  MillingForceModelTest.cpp
  EngagementCalculatorTest.cpp
  CuttingProcessTest.cpp
  GCodeReaderTest.cpp
  StlMeshFileTest.cpp
)
target_link_libraries(machining_tests PRIVATE vmtmachining GTest::gtest_main)
target_compile_definitions(machining_tests PRIVATE
  VMT_MACHINING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(machining_tests)
