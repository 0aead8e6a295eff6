# tests of continuum/ (one file per unit)
hscell_test(test_continuum
  SOURCES test_ode_solver.cpp test_depth_models.cpp test_heap_model.cpp test_work_precision.cpp test_stiffness.cpp
  LIBS hscell_continuum)
