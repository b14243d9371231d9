# libvmtcnc: the CNC's interpolator. G-code (the machining engine's reader) -> path in m ->
# look-ahead feed planning -> FIR-filtered setpoints (position, velocity, acceleration, jerk per
# axis), spindle and tool commands; vmt-cnc is its command line. CncCApi.cpp is the C API of
# Modelica models (library/VMT/CNC/Interpolation.mo): generated models link this archive and
# libvmtmachining before libvmtrt, which defines vmt_external_error.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

add_library(vmtcnc STATIC PathSegment.cpp FeedPlanner.cpp FirTrajectory.cpp NcProgram.cpp CncCApi.cpp)
target_include_directories(vmtcnc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vmtcnc PUBLIC vmtmachining Eigen3::Eigen)

add_executable(vmt-cnc vmt-cnc.cpp)
target_link_libraries(vmt-cnc PRIVATE vmtcnc CLI11::CLI11)
