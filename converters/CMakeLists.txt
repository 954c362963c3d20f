# gdl_converters: the scene model to glTF 2.0, OBJ/MTL and (through assimp)
# fbx, dae, stl, ply, 3mf, x3d. gdl2gltf is a thin program over it.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)

if(NOT TARGET gdl_imageio)
  # Until gdl_parser/CMakeLists.txt adds it itself.
  add_subdirectory(${PROJECT_SOURCE_DIR}/gdl_parser/imageio ${CMAKE_CURRENT_BINARY_DIR}/imageio)
endif()

add_library(gdl_converters
  src/animate.cpp
  src/assimp_writer.cpp
  src/batch.cpp
  src/convert.cpp
  src/convert_file.cpp
  src/export_model.cpp
  src/export_vertices.cpp
  src/gltf_json.cpp
  src/gltf_writer.cpp
  src/key_reduction.cpp
  src/obj_writer.cpp
  src/posture_file.cpp
  src/robot/mesh_mass.cpp
  src/robot/mjcf_writer.cpp
  src/robot/robot_files.cpp
  src/robot/robot_model.cpp
  src/robot/urdf_writer.cpp
  src/source_unit.cpp
  src/texture_images.cpp
  src/walk_recording.cpp
  src/world_scene.cpp
  src/write_model.cpp)
target_include_directories(gdl_converters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gdl_converters
  PUBLIC gdl_parser gdl_assembly Eigen3::Eigen
  PRIVATE gdl_imageio nlohmann_json::nlohmann_json Threads::Threads)

# assimp's writers (fbx, dae, stl, ply, 3mf, x3d) are the module
# gdl_assimp_writer, loaded the first time one is written
# (gdl/runtime_module.hpp): gdl2gltf starts without assimp's libraries. It
# links nothing of the project (--no-undefined checks it): it reads the export
# model's fields, and its vertices through gdl_converters' AssimpVertices.
gdl_add_module(gdl_assimp_writer src/assimp_module.cpp)
target_include_directories(gdl_assimp_writer PRIVATE
  $<TARGET_PROPERTY:gdl_converters,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(gdl_assimp_writer PRIVATE assimp::assimp)
add_dependencies(gdl_converters gdl_assimp_writer)

add_executable(gdl2gltf tools/gdl2gltf.cpp)
target_link_libraries(gdl2gltf PRIVATE gdl_converters CLI11::CLI11)
install(TARGETS gdl2gltf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
