# The version and commit a binary is built from, regenerated at every build (cheap: the file is
# rewritten only when the commit changes). Written once at configure time too, so it exists.
set(HSCELL_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
set(HSCELL_BUILD_INFO_ARGS -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${HSCELL_BUILD_INFO_CPP} -DVERSION=${PROJECT_VERSION}
    -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${HSCELL_BUILD_INFO_ARGS})
add_custom_target(hscell_build_info COMMAND ${CMAKE_COMMAND} ${HSCELL_BUILD_INFO_ARGS}
                  BYPRODUCTS ${HSCELL_BUILD_INFO_CPP} VERBATIM)

add_library(hscell_common
  input_error.cpp
  did_you_mean.cpp
  atomic_file.cpp
  resumable_file.cpp
  csv_table.cpp
  input_file.cpp
  progress.cpp
  ${HSCELL_BUILD_INFO_CPP}
  toml_limits.cpp
  output_path.cpp
  folder_lock.cpp
  parent_watch.cpp
  vtk_polydata.cpp
  vtk_imagedata.cpp
)
add_dependencies(hscell_common hscell_build_info)
target_include_directories(hscell_common PUBLIC ${PROJECT_SOURCE_DIR})
# libcsv (Debian libcsv-dev, no pkg-config file): the RFC 4180 reader behind CsvTable::parse.
find_path(LIBCSV_INCLUDE_DIR csv.h REQUIRED)
find_library(LIBCSV_LIBRARY csv REQUIRED)
target_include_directories(hscell_common PRIVATE ${LIBCSV_INCLUDE_DIR})
target_link_libraries(hscell_common PUBLIC nlohmann_json::nlohmann_json PRIVATE ${LIBCSV_LIBRARY})
