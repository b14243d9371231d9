# The super-element library: GoogleTest units on a chain with closed-form reduced matrices and
# modes, and run_structure.py, bodies built by scripts/build-body (gmsh, CalculiX, vmt-reduce)
# against the full CalculiX model and beam theory.
add_executable(structure_tests StructureTest.cpp)
target_link_libraries(structure_tests PRIVATE vmtstructure GTest::gtest_main)
gtest_discover_tests(structure_tests)

foreach(case cantilever static_tip bad_input simulated hammer hammer_impact)
  add_test(NAME structure/${case} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_structure.py $<TARGET_FILE:vmt-reduce> ${case}
           $<TARGET_FILE:vmtc>)
  set_tests_properties(structure/${case} PROPERTIES ENVIRONMENT "VMT_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache" TIMEOUT 300)
endforeach()
