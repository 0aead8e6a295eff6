# Bad input of every kind the program reads: exit code 2, a message naming the place, nothing written.
hscell_test(test_bad_inputs SOURCES test_bad_inputs.cpp LIBS hscell_common)
target_include_directories(test_bad_inputs PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(test_bad_inputs hscell)
# Numerical stress: dt up to and past the stability limit, extreme parameters, the watchdog.
hscell_test(test_stability SOURCES test_stability.cpp LIBS hscell_dem)
# Inputs that once hung or crashed (issue 19): refused up front, each under a timeout.
hscell_test(test_run_limits SOURCES test_run_limits.cpp)
target_include_directories(test_run_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(test_run_limits hscell)
# Run folders owned by one run: the lock, --overwrite, resume of a finished pour, orphans.
hscell_test(test_run_folders SOURCES test_run_folders.cpp)
target_include_directories(test_run_folders PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(test_run_folders hscell)
# The smaller mismatches of issue 19: overlap limit, empty scene, particles.from, echoed values, dry run.
hscell_test(test_input_details SOURCES test_input_details.cpp)
target_include_directories(test_input_details PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(test_input_details hscell)
