# gdl_assembly: articulated assemblies (docs/assembly.md) over the parser's
# scene model — the reader, forward kinematics, the live AssemblyScene (and
# build_scene, one Scene in a posture, for the converters), and load_model: a
# model or an assembly, whichever a path names. The Aquarobot's leg kinematics
# (angles, inverse solution, pad placement) live in the simulation, sim/.
add_library(gdl_assembly
  src/assembly_reader.cpp
  src/assembly_frames.cpp
  src/assembly_scene.cpp
  src/load_model.cpp)
target_include_directories(gdl_assembly PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gdl_assembly PUBLIC gdl_parser Eigen3::Eigen)
