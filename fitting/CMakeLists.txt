add_library(hscell_fitting
  nlinear_solver.cpp
  fit_data.cpp
  model.cpp
  bound_transform.cpp
  guess.cpp
  courrech_law.cpp
  models_janssen.cpp
  models_theta.cpp
  model_registry.cpp
  fit.cpp
  fit_report.cpp
)
target_include_directories(hscell_fitting PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_fitting PUBLIC hscell_common GSL::gsl)
