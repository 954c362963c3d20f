# The terrain side of the simulation: world loading, segment queries, foot
# placement and the dense ground truth. Test worlds are in ../data/.
gdl_add_test(NAME sim_terrain_test
  SOURCES world_test.cpp foot_placement_test.cpp
  LIBS gdl_sim gdl_converters
  LABELS sim TIMEOUT 300)
