# The doc test: the commands the READMEs show with their output, run and compared.
hscell_test(test_doc_commands SOURCES test_doc_commands.cpp LIBS hscell_common PROPERTIES TIMEOUT 1200)
add_dependencies(test_doc_commands hscell)
