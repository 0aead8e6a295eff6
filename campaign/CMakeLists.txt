# Campaigns: sweeps of scenes run as child processes (locally, over MPI, or as a Slurm array),
# their tables, post-processing and the figure driver.
add_library(hscell_campaign
  campaign.cpp
  runner.cpp
  results.cpp
  figures.cpp
  run_folder_view.cpp
  field_view.cpp
  side_view.cpp
  report.cpp
  mpi_runner.cpp
  driver.cpp
)
target_include_directories(hscell_campaign PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_campaign PUBLIC hscell_common hscell_dem)
target_compile_definitions(hscell_campaign PRIVATE HSCELL_FIGURES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/figures")
if(MPI_CXX_FOUND)
  target_link_libraries(hscell_campaign PUBLIC MPI::MPI_CXX)
  target_compile_definitions(hscell_campaign PRIVATE HSCELL_HAVE_MPI=1)
endif()
