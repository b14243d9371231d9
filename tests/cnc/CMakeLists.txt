add_executable(cnc_tests FeedPlannerTest.cpp)
# libvmtrt provides vmt_external_error, through which the C API reports bad arguments.
target_link_libraries(cnc_tests PRIVATE vmtcnc vmtrt GTest::gtest_main)
gtest_discover_tests(cnc_tests)
