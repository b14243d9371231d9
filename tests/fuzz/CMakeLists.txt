# libFuzzer targets: configure with -DVMT_FUZZ=ON and clang++ (scripts/fuzz does both).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VMT_FUZZ=ON needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()

set(VMT_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(VMT_FUZZ_SHIM -include ${CMAKE_CURRENT_SOURCE_DIR}/source_location_shim.h)

# The front end gets coverage instrumentation too, or libFuzzer would be blind inside the parser.
target_compile_options(vmtfrontend PRIVATE -fsanitize=fuzzer-no-link ${VMT_FUZZ_SANITIZERS} ${VMT_FUZZ_SHIM})

add_executable(parser_fuzz parser_fuzz.cpp)
target_compile_options(parser_fuzz PRIVATE -fsanitize=fuzzer ${VMT_FUZZ_SANITIZERS} ${VMT_FUZZ_SHIM})
target_link_options(parser_fuzz PRIVATE -fsanitize=fuzzer ${VMT_FUZZ_SANITIZERS})
target_link_libraries(parser_fuzz PRIVATE vmtfrontend)
