# The walking simulation (sim/): kinematics, gaits, the simulation loop and
# aquasim. Built only with the simulation (GDL_BUILD_SIM).
if(NOT TARGET gdl_sim)
  return()
endif()
gdl_add_test(NAME sim_kinematics_test
  SOURCES robot_dimensions_test.cpp ../models/model_support.cpp
  LIBS gdl_sim gdl_assembly gdl_imageio
  LABELS sim TIMEOUT 120)
# The terrain side (world, segment queries, foot placement, ground truth).
add_subdirectory(terrain)
gdl_add_test(NAME sim_ik_test
  SOURCES ik_test.cpp
  LIBS gdl_sim gdl_assembly
  LABELS sim TIMEOUT 120)
gdl_add_test(NAME sim_gait_test
  SOURCES gait_test.cpp
  LIBS gdl_sim
  LABELS sim TIMEOUT 60)
gdl_add_test(NAME sim_walk_test
  SOURCES walk_test.cpp
  LIBS gdl_sim gdl_test_support
  LABELS sim TIMEOUT 300)
# Collisions of the whole robot (report, avoid), on worlds of its own.
gdl_add_test(NAME sim_collision_test
  SOURCES collision_test.cpp
  LIBS gdl_sim gdl_assembly
  LABELS sim TIMEOUT 300)
# The tripod against walk.C's timing, stride and lift, and over terraces.
gdl_add_test(NAME sim_walkc_test
  SOURCES walkc_test.cpp
  LIBS gdl_sim
  LABELS sim TIMEOUT 300)
if(TARGET aquasim)
  find_package(nlohmann_json 3 REQUIRED)
  gdl_add_test(NAME sim_aquasim_test
    SOURCES aquasim_test.cpp
    LIBS nlohmann_json::nlohmann_json
    LABELS sim TIMEOUT 300)
  target_compile_definitions(sim_aquasim_test PRIVATE AQUASIM_BIN="$<TARGET_FILE:aquasim>")
  add_dependencies(sim_aquasim_test aquasim)
  if(TARGET gdl2gltf)
    target_compile_definitions(sim_aquasim_test PRIVATE GDL2GLTF_BIN="$<TARGET_FILE:gdl2gltf>")
    add_dependencies(sim_aquasim_test gdl2gltf)
  endif()
endif()
