add_executable(cnc_tests FeedPlannerTest.cpp)
# libvmtrt provides vmt_external_error, through which the C API reports bad arguments.
target_link_libraries(cnc_tests PRIVATE vmtcnc vmtrt GTest::gtest_main)
gtest_discover_tests(cnc_tests)

# The interpolator in simulated models: run_cnc.py against closed forms and error messages.
foreach(case circle_following broken_program gantry preload rotary_axes)
  add_test(NAME cnc/${case} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_cnc.py $<TARGET_FILE:vmtc> ${case})
  set_tests_properties(cnc/${case} PROPERTIES ENVIRONMENT "VMT_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache" TIMEOUT 600)
endforeach()
