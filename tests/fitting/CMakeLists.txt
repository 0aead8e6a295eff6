# tests of fitting/ (one file per unit)
hscell_test(test_fitting_nist SOURCES test_nist_strd.cpp LIBS hscell_fitting)
