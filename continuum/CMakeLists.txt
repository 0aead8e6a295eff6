add_library(hscell_continuum
  ode_solver.cpp
  parameters.cpp
  geometry.cpp
  janssen_law.cpp
  depth_profile.cpp
  heap_model.cpp
  kappa_table.cpp
  dem_run.cpp
  work_precision.cpp
  model_tables.cpp
)
target_include_directories(hscell_continuum PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_continuum
  PUBLIC hscell_common
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared tomlplusplus::tomlplusplus)
