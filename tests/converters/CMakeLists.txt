# Tests of gdl_imageio and gdl_converters / gdl2gltf. The validator tests run
# the Khronos glTF-Validator (tools/validator, installed by tools/setup-deps.sh)
# through node and fail on any message it reports.
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(gdl_converter_test_support STATIC support.cpp)
target_link_libraries(gdl_converter_test_support
  PUBLIC gdl_converters gdl_imageio gdl_test_support nlohmann_json::nlohmann_json)
target_include_directories(gdl_converter_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gdl_converter_test_support
  PUBLIC GDL2GLTF_EXE="$<TARGET_FILE:gdl2gltf>")

gdl_add_test(NAME converters_imageio SOURCES test_imageio.cpp
  LIBS gdl_converter_test_support LABELS converters TIMEOUT 60)
# In three parts: the large terrains take 15 s in a Release build but three
# minutes under ASan+UBSan, one after another on one core (tools/test-sanitize.sh).
gdl_add_test(NAME converters_export_model SOURCES test_export_model.cpp
  LIBS gdl_converter_test_support LABELS converters TIMEOUT 60
  SPLIT "[pieces]" "[direct]" "~[pieces]~[direct]")
gdl_add_test(NAME converters_readback SOURCES test_readback.cpp
  LIBS gdl_converter_test_support assimp::assimp LABELS converters TIMEOUT 120)
gdl_add_test(NAME converters_validator SOURCES test_validator.cpp
  LIBS gdl_converter_test_support LABELS converters validator TIMEOUT 900)
gdl_add_test(NAME converters_cli SOURCES test_cli.cpp
  LIBS gdl_converter_test_support LABELS converters cli TIMEOUT 300)
# The CLI tests run the program itself.
add_dependencies(converters_cli gdl2gltf)
target_compile_definitions(converters_cli PRIVATE OSG_IMAGES_MODULE="$<TARGET_FILE:gdl_osg_images>"
  ASSIMP_WRITER_MODULE="$<TARGET_FILE:gdl_assimp_writer>")
add_dependencies(converters_validator gdl2gltf)
gdl_add_test(NAME converters_assembly SOURCES test_assembly.cpp
  LIBS gdl_converter_test_support gdl_assembly assimp::assimp LABELS converters assembly validator TIMEOUT 300)
add_dependencies(converters_assembly gdl2gltf gdlinfo)
target_compile_definitions(converters_assembly PRIVATE GDLINFO_EXE="$<TARGET_FILE:gdlinfo>")

# URDF and MJCF (converters/README.md, "URDF and MJCF"): read back by the real
# tools, urdfdom's check_urdf and parser and MuJoCo's compiler.
# MuJoCo's CMake package names the qhull headers (libqhull-dev) among its own.
find_package(mujoco REQUIRED)
find_package(urdfdom REQUIRED HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/urdfdom/cmake)
find_program(CHECK_URDF check_urdf REQUIRED)
gdl_add_test(NAME converters_robot_export SOURCES test_robot_export.cpp
  LIBS gdl_converter_test_support gdl_assembly mujoco::mujoco urdfdom::urdfdom_model
  LABELS converters robot cli TIMEOUT 300)
add_dependencies(converters_robot_export gdl2gltf)
