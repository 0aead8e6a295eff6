# DEM benchmarks
