add_executable(hscell
  main.cpp
  cmd_run.cpp
  cmd_campaign.cpp
  cmd_fit.cpp
  cmd_model.cpp
  cmd_plot.cpp
  cmd_report.cpp
  cmd_export_lammps.cpp
  cmd_keys.cpp
  pour_continuation.cpp
)
target_compile_definitions(hscell PRIVATE HSCELL_VERSION="${PROJECT_VERSION}")
target_link_libraries(hscell PRIVATE hscell_campaign hscell_dem hscell_fitting hscell_continuum hscell_common CLI11::CLI11)
