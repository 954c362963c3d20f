# gdl_parser: the NPSGDL2 grammar, its lowering into the scene model, the
# canonical printer, and the gdlinfo / gdlfmt tools. Needs no OpenSceneGraph
# and no display; image decoding is plugged in from gdl_imageio.
add_library(gdl_parser
  src/source.cpp
  src/tokens.cpp
  src/primitive_parser.cpp
  src/grammar.cpp
  src/parse.cpp
  src/parse_parallel.cpp
  src/command_reader.cpp
  src/diagnostics.cpp
  src/matrix_stack.cpp
  src/polygon.cpp
  src/terrain_reader.cpp
  src/lower.cpp
  src/lower_primitive.cpp
  src/lower_lights.cpp
  src/session.cpp
  src/scene.cpp
  src/scene_geometry.cpp
  src/info.cpp
  src/printer.cpp
  src/scene_compare.cpp
  src/exit_code.cpp
  src/output_file.cpp
  src/caching_image_reader.cpp
  src/huge_pages.cpp
  src/length_unit.cpp
  src/xml_text.cpp
  src/runtime_module.cpp
  src/install_paths.cpp
  src/version.cpp
)
target_include_directories(gdl_parser
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# fast_float (header-only, Debian's libfast-float-dev) reads the numbers.
find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)
target_include_directories(gdl_parser SYSTEM PRIVATE ${FAST_FLOAT_INCLUDE_DIR})
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
target_link_libraries(gdl_parser PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
# The build's directories and the install's (gdl/install_paths.hpp): the
# install's both relative to its bin/ (a moved install) and absolute (code in
# a library installed elsewhere: the Python module).
file(RELATIVE_PATH _bin_to_modules ${CMAKE_INSTALL_FULL_BINDIR}
     ${GDL_INSTALL_FULL_MODULE_DIR})
file(RELATIVE_PATH _bin_to_data ${CMAKE_INSTALL_FULL_BINDIR}
     ${GDL_INSTALL_FULL_DATA_DIR})
set_source_files_properties(src/install_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "GDL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";GDL_BINARY_DIR=\"${PROJECT_BINARY_DIR}\";GDL_MODULE_DIR=\"${GDL_MODULE_DIR}\";GDL_INSTALL_MODULE_DIR=\"${GDL_INSTALL_FULL_MODULE_DIR}\";GDL_INSTALL_DATA_DIR=\"${GDL_INSTALL_FULL_DATA_DIR}\";GDL_BIN_TO_MODULE_DIR=\"${_bin_to_modules}\";GDL_BIN_TO_DATA_DIR=\"${_bin_to_data}\"")
set_source_files_properties(src/version.cpp PROPERTIES
  COMPILE_DEFINITIONS "GDL_VERSION=\"${PROJECT_VERSION}\"")
set_target_properties(gdl_parser PROPERTIES POSITION_INDEPENDENT_CODE ON)
# No fused multiply-adds where the target has them (GCC contracts by
# default): the terrain reader and the general lowering compute the same
# coordinates in different places, and must get the same bits.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(gdl_parser PRIVATE -ffp-contract=off)
endif()

foreach(_sub imageio assembly commands)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_sub}/CMakeLists.txt)
    add_subdirectory(${_sub})
  endif()
endforeach()

add_executable(gdlinfo tools/gdlinfo.cpp)
target_link_libraries(gdlinfo PRIVATE gdl_commands gdl_imageio CLI11::CLI11)

add_executable(gdlfmt tools/gdlfmt.cpp)
target_link_libraries(gdlfmt PRIVATE gdl_commands CLI11::CLI11)
install(TARGETS gdlinfo gdlfmt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
