# libvmtstructure: flexible structure from FE models. Reads the matrices an FE code assembled
# (CalculiX matrix storage, Matrix Market) and the mesh's nodes, reduces them by Craig-Bampton
# (CHOLMOD from SuiteSparse for the factorization, Spectra's shift-invert Lanczos for the modes:
# no hand-written solver) and writes and reads the super-element file; vmt-reduce is its command
# line. It does not depend on the compiler or the solver runtime. SuperElementCApi.cpp is the C API
# of Modelica models (library/VMT/Structure.mo): generated models link this archive
# (-lvmtstructure) before libvmtrt, which defines vmt_external_error.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_path(VMT_CHOLMOD_INCLUDE cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(VMT_CHOLMOD cholmod REQUIRED)
find_path(VMT_SPECTRA_INCLUDE Spectra/SymGEigsShiftSolver.h REQUIRED)

add_library(vmtstructure STATIC FeModel.cpp MeshNodes.cpp CraigBampton.cpp SuperElementFile.cpp SuperElementCApi.cpp)
target_include_directories(vmtstructure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE ${VMT_CHOLMOD_INCLUDE} ${VMT_SPECTRA_INCLUDE})
target_link_libraries(vmtstructure PUBLIC Eigen3::Eigen PRIVATE ${VMT_CHOLMOD})

add_executable(vmt-reduce vmt-reduce.cpp)
target_link_libraries(vmt-reduce PRIVATE vmtstructure CLI11::CLI11)
