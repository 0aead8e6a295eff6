add_library(hscell_fitting
  placeholder.cpp
)
target_include_directories(hscell_fitting PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_fitting PUBLIC hscell_common GSL::gsl)
