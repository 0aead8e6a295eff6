# tests of campaign/ and figures/
