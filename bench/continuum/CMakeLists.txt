# continuum benchmarks: the work-precision table (see README.md beside this file)
add_executable(bench_continuum_work_precision work_precision.cpp)
target_link_libraries(bench_continuum_work_precision PRIVATE hscell_continuum)
