# The engine core (no I/O library) and, under pour/, protocol/ and io/, the study's measurements,
# the protocols and their run folders.
add_library(hscell_dem
  particles.cpp
  cell_grid.cpp
  neighbor_list.cpp
  flight_group.cpp
  forces.cpp
  kept_contacts.cpp
  integrator.cpp
  sleep.cpp
  world.cpp
  watchdog.cpp
)
target_include_directories(hscell_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hscell_dem PUBLIC hscell_common Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX)

# The scene and its edges: TOML, outputs, protocols.
target_sources(hscell_dem PRIVATE
  scene_check.cpp
  scene_release_box.cpp
  run_cost.cpp
  scene_world.cpp
  scene_rough_walls.cpp
  io/scene_keys.cpp
  io/scene_toml.cpp
  io/run_writers.cpp
  protocol/free_protocol.cpp
  io/free_run.cpp
  io/pour_run.cpp
  io/lammps_files.cpp
  io/lammps_pour.cpp
  io/lammps_pour_measure.cpp
  io/scene_particles.cpp
  io/snapshots.cpp
  io/particle_frames.cpp
  io/contact_list.cpp
  io/wall_geometry.cpp
  io/frame_series.cpp
  io/checkpoint.cpp
  io/provenance.cpp
  io/run_folder.cpp
  io/batch_digest.cpp
)

# The study's pour protocol.
target_sources(hscell_dem PRIVATE
  pour/pile_geometry.cpp
  pour/pile_stresses.cpp
  pour/depth_profile.cpp
  pour/stress_field.cpp
  pour/contact_clusters.cpp
  pour/flat_plate_rollers.cpp
  pour/release_box.cpp
  protocol/pour_protocol.cpp
  pour/batch_eta.cpp
  io/pour_outputs.cpp
  io/profile_output.cpp
  io/field_output.cpp
)
