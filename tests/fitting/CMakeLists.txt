# tests of fitting/ (one file per unit)
hscell_test(test_fitting_nist SOURCES test_nist_strd.cpp LIBS hscell_fitting)
hscell_test(test_fitting_models SOURCES test_models.cpp LIBS hscell_fitting)
hscell_test(test_fitting_guess SOURCES test_starting_guess.cpp LIBS hscell_fitting)
