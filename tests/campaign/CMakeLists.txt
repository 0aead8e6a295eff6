# tests of campaign/ and figures/
hscell_test(test_campaign_spec SOURCES test_campaign_spec.cpp LIBS hscell_campaign)
hscell_test(test_campaign_resume SOURCES test_campaign_resume.cpp LIBS hscell_campaign)
hscell_test(test_campaign_cli SOURCES test_campaign_cli.cpp LIBS hscell_campaign)
add_dependencies(test_campaign_cli hscell)
add_dependencies(test_campaign_resume hscell)
