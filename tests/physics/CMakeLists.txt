# The kinematic walk under MuJoCo (physics/): the real MJCF export, the real
# simulation, MuJoCo 2.2.2's own stepping.
if(TARGET gdl_physics)
  gdl_add_test(NAME physics_walk_test SOURCES walk_test.cpp
    LIBS gdl_physics gdl_sim gdl_converters LABELS physics sim TIMEOUT 300)
endif()
