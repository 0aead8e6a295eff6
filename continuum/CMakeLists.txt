add_library(hscell_continuum
  placeholder.cpp
)
target_include_directories(hscell_continuum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_continuum PUBLIC hscell_common SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
