# The bad-input corpus (issue 5), which is also the parser's corpus of golden
# errors: every file here fails with the diagnostic pinned in expected.txt, through the library and through gdlinfo/gdl2gltf;
# and the converter's output safety (unwritable directory, /dev/full, output
# equal to the input, batch mode past bad files).
gdl_add_test(NAME bad_inputs SOURCES bad_inputs_test.cpp
  LIBS gdl_parser gdl_imageio gdl_test_support LABELS bad hardening cli TIMEOUT 600)
target_compile_definitions(bad_inputs PRIVATE
  GDLINFO_EXE="$<TARGET_FILE:gdlinfo>" GDL2GLTF_EXE="$<TARGET_FILE:gdl2gltf>")
# The test runs the programs themselves.
add_dependencies(bad_inputs gdlinfo gdl2gltf)
