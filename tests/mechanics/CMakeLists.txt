# Machine mechanics (VMT.Mechanics.Frames): run_mechanics.py, against closed forms and independent
# solves; the flexible beam is built by scripts/build-body (gmsh, CalculiX, vmt-reduce).
foreach(case moving_mass moving_track carriage energy beyond_track drive_supports motor_on_bed spindle hammer_accelerometer)
  add_test(NAME mechanics/${case} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_mechanics.py $<TARGET_FILE:vmtc>
           $<TARGET_FILE:vmt-reduce> ${case})
  set_tests_properties(mechanics/${case} PROPERTIES ENVIRONMENT "VMT_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache" TIMEOUT 600)
endforeach()
