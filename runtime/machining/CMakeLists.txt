# libvmtmachining: the cutting-process half of the virtual machine tool (tri-dexel workpiece,
# exact swept-volume material removal, tool-workpiece engagement, mechanistic milling forces,
# G-code reader, STL import/export) and the vmt-cut command-line tool. It does not depend on the
# compiler. CGAL is confined to StlMeshFile.cpp so that only that file pays its compile time.
# MachiningCApi.cpp is the C API of Modelica models (library/VMT/Machining.mo): generated models
# link this archive (-lvmtmachining) before libvmtrt, which defines vmt_external_error; programs
# that do not call the C API do not pull it in, and need no libvmtrt.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(CLI11 REQUIRED)

add_library(vmtmachining STATIC
  CuttingTool.cpp
  ToolPose.cpp
  DexelWorkpiece.cpp
  SweptVolumeRemoval.cpp
  CuttingCoefficients.cpp
  EngagementCalculator.cpp
  MillingForceModel.cpp
  CuttingProcess.cpp
  GCodeReader.cpp
  DexelMesher.cpp
  StlMeshFile.cpp
  MachiningCApi.cpp
)
target_include_directories(vmtmachining PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vmtmachining PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)

add_executable(vmt-cut vmt-cut.cpp)
target_link_libraries(vmt-cut PRIVATE vmtmachining CLI11::CLI11)

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../bench/machining ${CMAKE_BINARY_DIR}/bench/machining)


