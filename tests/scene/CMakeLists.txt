# The scene model's own helpers (gdl/scene_geometry.hpp) and the live
# assembly scene (gdl/assembly_scene.hpp).
gdl_add_test(NAME scene_tests
  SOURCES scene_geometry_test.cpp assembly_scene_test.cpp
  LIBS gdl_parser gdl_assembly
  LABELS scene
  TIMEOUT 120)
