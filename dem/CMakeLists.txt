add_library(hscell_dem
  placeholder.cpp
)
target_include_directories(hscell_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_dem PUBLIC hscell_common Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)
