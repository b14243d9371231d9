# Tests of libvmtrt. runtime_tests (GoogleTest) drives the Simulator and runModel with the
# hand-written models of TestModels.h; check_mat.py reads the MAT files of a real run with scipy,
# independently of the writer.
add_executable(runtime_tests SimulatorTest.cpp CommandLineTest.cpp OutputSelectionTest.cpp StateSelectionTest.cpp
               InitialSystemTest.cpp EventIterationTest.cpp SweepTest.cpp)
target_link_libraries(runtime_tests PRIVATE vmtrt GTest::gtest_main)
gtest_discover_tests(runtime_tests)

# Replaces the global operator new to count allocations in the step loop: a program of its own.
add_executable(runtime_allocation_tests AllocationTest.cpp)
target_link_libraries(runtime_allocation_tests PRIVATE vmtrt GTest::gtest_main)
# GCC sees the replaced delete's free() inlined next to new-expressions and warns of a mismatch.
target_compile_options(runtime_allocation_tests PRIVATE -Wno-mismatched-new-delete)
gtest_discover_tests(runtime_allocation_tests)

# A generated program's stand-in, and a writer killed before closing its file.
add_executable(linear_decay_model LinearDecayMain.cpp)
target_link_libraries(linear_decay_model PRIVATE vmtrt)
add_executable(mat_truncation_fixture MatTruncationFixture.cpp)
target_link_libraries(mat_truncation_fixture PRIVATE vmtrt)
add_dependencies(runtime_tests linear_decay_model mat_truncation_fixture runtime_allocation_tests)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME runtime_mat_scipy
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_mat.py $<TARGET_FILE:linear_decay_model>
          $<TARGET_FILE:mat_truncation_fixture> ${CMAKE_CURRENT_BINARY_DIR}/mat_check)
set_tests_properties(runtime_mat_scipy PROPERTIES PASS_REGULAR_EXPRESSION "all MAT checks passed" TIMEOUT 120)
