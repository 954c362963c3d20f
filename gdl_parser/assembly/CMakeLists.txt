# gdl_assembly: articulated assemblies (docs/assembly.md) over the parser's
# scene model — the reader, forward and inverse kinematics of the Aquarobot's
# legs, a builder of one Scene in a posture for the converters, and
# load_model: a model or an assembly, whichever a path names.
add_library(gdl_assembly
  src/assembly_reader.cpp
  src/assembly_frames.cpp
  src/assembly_scene.cpp
  src/leg_kinematics.cpp
  src/load_model.cpp)
target_include_directories(gdl_assembly PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gdl_assembly PUBLIC gdl_parser Eigen3::Eigen)
