add_library(hscell_campaign
  placeholder.cpp
)
target_include_directories(hscell_campaign PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_campaign PUBLIC hscell_common hscell_dem hscell_fitting hscell_continuum)
