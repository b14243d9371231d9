add_subdirectory(compiler)
add_subdirectory(machining)

# Golden-file tests: one ctest test per .mo file under tests/golden/<suite>/.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB golden_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*/*.mo)
foreach(file IN LISTS golden_files)
  file(RELATIVE_PATH name ${CMAKE_CURRENT_SOURCE_DIR}/golden ${file})
  add_test(NAME golden/${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.py $<TARGET_FILE:vmtc> ${file})
endforeach()

option(VMT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(VMT_FUZZ)
  add_subdirectory(fuzz)
endif()
