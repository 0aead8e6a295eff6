# DEM benchmarks: see bench/README.md.
add_executable(bench_dem_kernel bench_kernel.cpp)
target_link_libraries(bench_dem_kernel PRIVATE hscell_dem benchmark::benchmark)
target_compile_definitions(bench_dem_kernel PRIVATE HSCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(bench_dem_work_precision bench_work_precision.cpp)
target_link_libraries(bench_dem_work_precision PRIVATE hscell_dem)
add_executable(bench_dem_sleep_timeline sleep_timeline.cpp)
target_link_libraries(bench_dem_sleep_timeline PRIVATE hscell_dem)
