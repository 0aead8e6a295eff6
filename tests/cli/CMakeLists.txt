hscell_test(test_run_cli SOURCES test_run_cli.cpp LIBS hscell_common nlohmann_json::nlohmann_json)
add_dependencies(test_run_cli hscell)
hscell_test(test_resume SOURCES test_resume.cpp LIBS hscell_common nlohmann_json::nlohmann_json)
add_dependencies(test_resume hscell)
