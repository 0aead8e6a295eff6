# Benchmarks: see bench/README.md for each command and the latest tables.
add_subdirectory(dem)
add_subdirectory(continuum)
