hscell_test(test_dem_physics SOURCES
  test_collisions.cpp
  LIBS hscell_dem)
