# The kinematic walk under MuJoCo (physics/): the real MJCF export, the real
# simulation, MuJoCo 2.2.2's own stepping.
find_package(nlohmann_json 3 REQUIRED)
if(TARGET gdl_physics)
  gdl_add_test(NAME physics_walk_test SOURCES walk_test.cpp
    LIBS gdl_physics gdl_sim gdl_converters nlohmann_json::nlohmann_json
    LABELS physics sim TIMEOUT 300)
  add_dependencies(physics_walk_test aquasim)
  target_compile_definitions(physics_walk_test PRIVATE AQUASIM_EXE="$<TARGET_FILE:aquasim>")
  gdl_add_test(NAME physics_terrain_test SOURCES terrain_test.cpp
    LIBS gdl_physics gdl_sim gdl_converters nlohmann_json::nlohmann_json
    LABELS physics sim TIMEOUT 300)
  add_dependencies(physics_terrain_test aquasim)
  target_compile_definitions(physics_terrain_test PRIVATE AQUASIM_EXE="$<TARGET_FILE:aquasim>")
endif()
