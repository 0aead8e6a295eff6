# continuum benchmarks
