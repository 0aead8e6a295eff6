# tests of continuum/ (one file per unit)
hscell_test(test_continuum
  SOURCES test_ode_solver.cpp test_depth_models.cpp test_heap_model.cpp test_work_precision.cpp test_stiffness.cpp
  LIBS hscell_continuum)
# End-to-end tests of `hscell model`; they run the hscell binary, so build it first.
hscell_test(test_continuum_cli
  SOURCES test_model_cli.cpp
  LIBS hscell_continuum)
add_dependencies(test_continuum_cli hscell)
