# Bad input of every kind the program reads: exit code 2, a message naming the place, nothing written.
hscell_test(test_bad_inputs SOURCES test_bad_inputs.cpp LIBS hscell_common)
target_include_directories(test_bad_inputs PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(test_bad_inputs hscell)
# Numerical stress: dt up to and past the stability limit, extreme parameters, the watchdog.
hscell_test(test_stability SOURCES test_stability.cpp LIBS hscell_dem)
