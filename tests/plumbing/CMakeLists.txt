# The tool plumbing every program shares (issue 9): the exit-code wrapper,
# atomic output, the image cache, load_model, and the exit codes of every
# command run as a user runs it.
find_package(CLI11 REQUIRED)
gdl_add_test(NAME plumbing_tests
  SOURCES exit_code_test.cpp output_file_test.cpp caching_image_reader_test.cpp
          load_model_test.cpp commands_test.cpp
  LIBS gdl_converters gdl_assembly gdl_imageio gdl_test_support CLI11::CLI11
  LABELS plumbing cli TIMEOUT 120)
target_compile_definitions(plumbing_tests PRIVATE
  GDLINFO_EXE="$<TARGET_FILE:gdlinfo>" GDLFMT_EXE="$<TARGET_FILE:gdlfmt>"
  GDL2GLTF_EXE="$<TARGET_FILE:gdl2gltf>" GDL_TERRAIN_GEN_EXE="$<TARGET_FILE:gdl_terrain_gen>")
add_dependencies(plumbing_tests gdlinfo gdlfmt gdl2gltf gdl_terrain_gen)
