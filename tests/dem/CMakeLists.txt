hscell_test(test_dem_physics SOURCES
  test_collisions.cpp
  test_conservation.cpp
  test_friction.cpp
  test_rolling.cpp
  test_neighbor_list.cpp
  test_kept_contacts.cpp
  test_flight_group.cpp
  test_lammps_crosscheck.cpp
  test_scene.cpp
  test_pour_measures.cpp
  test_depth_profile.cpp
  test_pour.cpp
  test_pour_release.cpp
  test_protocol_stages.cpp
  test_plane_contact.cpp
  test_batch_eta.cpp
  test_threads.cpp
  test_sleep.cpp
  test_watchdog.cpp
  test_integrator_stability.cpp
  test_lammps_truncation.cpp
  test_run_cost.cpp
  test_wall_geometry.cpp
  LIBS hscell_dem)

# The 2-D coarse-grained fields (dem/pour/stress_field.hpp): a small pour, seconds.
hscell_test(test_dem_fields SOURCES test_stress_field.cpp LIBS hscell_dem)
