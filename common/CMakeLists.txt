add_library(hscell_common
  input_error.cpp
  did_you_mean.cpp
  atomic_file.cpp
  resumable_file.cpp
  csv_table.cpp
  input_file.cpp
  progress.cpp
  toml_limits.cpp
  output_path.cpp
  folder_lock.cpp
  parent_watch.cpp
)
target_include_directories(hscell_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_common PUBLIC nlohmann_json::nlohmann_json)
