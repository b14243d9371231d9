find_package(FLEX 2.6 REQUIRED)
find_package(BISON 3.8 REQUIRED)

set(VMT_LIBRARY_DIR "${PROJECT_SOURCE_DIR}/library" CACHE PATH "Directory holding the VMT Modelica library")

bison_target(ModelicaParser parser/parser.y ${CMAKE_CURRENT_BINARY_DIR}/parser.tab.cpp
             DEFINES_FILE ${CMAKE_CURRENT_BINARY_DIR}/parser.tab.hpp)
flex_target(ModelicaLexer lexer/lexer.l ${CMAKE_CURRENT_BINARY_DIR}/lexer.yy.cpp)
add_flex_bison_dependency(ModelicaLexer ModelicaParser)

add_library(vmtfrontend STATIC
  diagnostics/Diagnostics.cpp
  diagnostics/Codes.cpp
  ast/Ast.cpp
  parser/ParseDriver.cpp
  load/Loader.cpp
  instantiate/Evaluate.cpp
  instantiate/Instantiate.cpp
  instantiate/ClassRestrictions.cpp
  flatten/Flatten.cpp
  flatten/AlgorithmSections.cpp
  flatten/FunctionOutputs.cpp
  ast/Printer.cpp
  ast/ArrayIndices.cpp
  flat/FlatModel.cpp
  flat/Printer.cpp
  flat/Check.cpp
  flat/Shapes.cpp
  differentiate/FunctionDerivatives.cpp
  symbolic/ExpressionGraph.cpp
  dae/Lower.cpp
  alias/Alias.cpp
  match/Matching.cpp
  index_reduce/IndexReduction.cpp
  blt/Blt.cpp
  initialization/Initialization.cpp
  structure/StructuralAnalysis.cpp
  codegen/Builtins.cpp
  codegen/CodeGen.cpp
  codegen/Generator.cpp
  codegen/Expressions.cpp
  codegen/Tables.cpp
  codegen/Jacobian.cpp
  codegen/Events.cpp
  codegen/StateSets.cpp
  codegen/Layout.cpp
  codegen/Functions.cpp
  codegen/ArrayFunctions.cpp
  codegen/LoopRolling.cpp
  ${BISON_ModelicaParser_OUTPUTS}
  ${FLEX_ModelicaLexer_OUTPUTS}
)
target_include_directories(vmtfrontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(vmtfrontend PUBLIC VMT_LIBRARY_DIR="${VMT_LIBRARY_DIR}" VMT_VERSION="${PROJECT_VERSION}")
# flex-generated code trips -Wextra with unused parameters and sign comparisons it cannot avoid.
set_source_files_properties(${FLEX_ModelicaLexer_OUTPUTS} PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter;-Wno-sign-compare;-Wno-unused-function")

find_package(CLI11 REQUIRED)
add_executable(vmtc driver/main.cpp)
target_link_libraries(vmtc PRIVATE vmtfrontend CLI11::CLI11)
