hscell_test(test_common SOURCES test_csv_table.cpp test_did_you_mean.cpp test_atomic_file.cpp test_toml_limits.cpp LIBS hscell_common)
