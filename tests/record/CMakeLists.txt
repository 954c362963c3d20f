# Recorded walks as animated glTF (gdl/walk_recording.hpp): synthetic walks of
# the Aquarobot, read back by hand and checked by the Khronos validator.
gdl_add_test(NAME record_walk SOURCES test_walk_recording.cpp
  LIBS gdl_converter_test_support LABELS record validator TIMEOUT 300)
gdl_add_test(NAME record_cli SOURCES test_record_cli.cpp
  LIBS gdl_converter_test_support LABELS record cli TIMEOUT 300)
add_dependencies(record_cli gdl2gltf)
# aquasim --record: only where the simulation is built.
if(TARGET aquasim)
  gdl_add_test(NAME record_aquasim SOURCES test_aquasim_record.cpp
    LIBS gdl_converter_test_support LABELS record sim validator TIMEOUT 600)
  add_dependencies(record_aquasim aquasim)
  target_compile_definitions(record_aquasim PRIVATE AQUASIM_EXE="$<TARGET_FILE:aquasim>")
endif()
