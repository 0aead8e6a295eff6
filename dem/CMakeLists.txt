# The engine core (no I/O library) and, under io/ and pour/, its edges and the study's protocol.
add_library(hscell_dem
  particles.cpp
  cell_grid.cpp
  neighbor_list.cpp
  forces.cpp
  integrator.cpp
  world.cpp
)
target_include_directories(hscell_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_dem PUBLIC hscell_common Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)
