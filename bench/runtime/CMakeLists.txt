# Cost per step and per residual evaluation of the solver runtime on a first-order cascade.
add_executable(runtime_bench CascadeBench.cpp)
target_link_libraries(runtime_bench PRIVATE vmtrt)
