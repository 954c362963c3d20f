# gdl_assembly: articulated assemblies (docs/assembly.md) over the parser's
# scene model — the reader, forward kinematics, and a builder of one Scene in
# a posture for the converters. The Aquarobot's leg kinematics (angles,
# inverse solution, pad placement) live in the simulation, sim/.
add_library(gdl_assembly
  src/assembly_reader.cpp
  src/assembly_frames.cpp
  src/assembly_scene.cpp)
target_include_directories(gdl_assembly PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gdl_assembly PUBLIC gdl_parser Eigen3::Eigen)
