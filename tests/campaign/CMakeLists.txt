# tests of campaign/ and figures/
hscell_test(test_campaign_spec SOURCES test_campaign_spec.cpp LIBS hscell_campaign)
hscell_test(test_campaign_resume SOURCES test_campaign_resume.cpp LIBS hscell_campaign)
# The CLI tests share one tiny study, run by the first and resumed by the others: one at a time
# (a resource lock), in a folder of this build that a fixture empties first, so that no result
# of an earlier build or run is resumed.
set(campaign_cli_dir ${CMAKE_CURRENT_BINARY_DIR}/campaign_cli_work)
add_test(NAME campaign_cli_fresh_folder COMMAND ${CMAKE_COMMAND} -E rm -rf ${campaign_cli_dir})
set_tests_properties(campaign_cli_fresh_folder PROPERTIES FIXTURES_SETUP campaign_cli RESOURCE_LOCK campaign_cli)
hscell_test(test_campaign_cli SOURCES test_campaign_cli.cpp LIBS hscell_campaign
  PROPERTIES FIXTURES_REQUIRED campaign_cli RESOURCE_LOCK campaign_cli
             ENVIRONMENT HSCELL_CAMPAIGN_TEST_DIR=${campaign_cli_dir})
add_dependencies(test_campaign_cli hscell)
add_dependencies(test_campaign_resume hscell)
