include(GoogleTest)

# hscell_test(NAME SOURCES... LIBS lib... [PROPERTIES prop value ...]): one GoogleTest
# executable registered with ctest, each of its tests a ctest test.
function(hscell_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    HSCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HSCELL_BINARY="$<TARGET_FILE:hscell>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ${T_PROPERTIES})
endfunction()

add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(fitting)
add_subdirectory(continuum)
add_subdirectory(campaign)
add_subdirectory(cli)
add_subdirectory(reliability)
add_subdirectory(docs)
add_subdirectory(architecture)
