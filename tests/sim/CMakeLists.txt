# The walking simulation (sim/): kinematics, gaits, the simulation loop and
# aquasim. Built only with the simulation (GDL_BUILD_SIM).
if(NOT TARGET gdl_sim)
  return()
endif()
gdl_add_test(NAME sim_kinematics_test
  SOURCES robot_dimensions_test.cpp ../models/model_support.cpp
  LIBS gdl_sim gdl_assembly gdl_imageio
  LABELS sim TIMEOUT 120)
