# Recorded walks as animated glTF (gdl/walk_recording.hpp): synthetic walks of
# the Aquarobot, read back by hand and checked by the Khronos validator.
gdl_add_test(NAME record_walk SOURCES test_walk_recording.cpp
  LIBS gdl_converter_test_support LABELS record validator TIMEOUT 300)
gdl_add_test(NAME record_cli SOURCES test_record_cli.cpp
  LIBS gdl_converter_test_support LABELS record cli TIMEOUT 300)
add_dependencies(record_cli gdl2gltf)
