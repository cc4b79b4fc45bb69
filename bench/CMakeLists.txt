# Kernel benchmarks (Google Benchmark); never part of the timed test suite.
# The side-by-side comparison with LAMMPS is compare_lammps.sh beside this file.
find_package(benchmark REQUIRED)
add_executable(enskog_bench bench_step.cpp bench_machine.cpp)
target_link_libraries(enskog_bench PRIVATE enskog_lib benchmark::benchmark)
# BM_PaperRunSteps reads examples/paper_dense_inelastic.toml.
target_compile_definitions(enskog_bench PRIVATE ENSKOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(enskog_edmd_bench bench_edmd.cpp)
target_link_libraries(enskog_edmd_bench PRIVATE enskog_lib)
