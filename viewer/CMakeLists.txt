# gdl_viewer: the OpenSceneGraph side. One builder from the scene model to an
# OSG graph (scene_graph.cpp), used by gdlview, the osgdb_gdl plugin and
# aquasim's window. Needs a display only to draw, never to build or convert.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgGA osgUtil osgViewer osgText)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenGL REQUIRED)

add_library(gdl_viewer
  src/state_sets.cpp
  src/scene_graph.cpp
  src/assembly_graph.cpp
  src/converted_assembly.cpp
  src/lod_forcing.cpp
  src/foreign_model.cpp
  src/model_loader.cpp
  src/render.cpp
  src/local_origin.cpp
  src/drawn_frames.cpp
  src/overlays.cpp
  src/picking.cpp
  src/gdlview.cpp
  src/inspector.cpp
  src/gdlview_window.cpp)
target_include_directories(gdl_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(gdl_viewer SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(gdl_viewer
  PUBLIC gdl_parser gdl_assembly gdl_imageio ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL
  PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
# The plugin is a shared object: everything it links must be position independent.
set_target_properties(gdl_viewer gdl_imageio gdl_assembly PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/gdlview.cpp)
  add_executable(gdlview tools/gdlview.cpp)
  target_link_libraries(gdlview PRIVATE gdl_viewer CLI11::CLI11)
  install(TARGETS gdlview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# aquasim's window: gdl_viewer over the simulation (the simulation never
# depends on the viewer; aquasim/ links this when it exists).
if(GDL_BUILD_SIM AND EXISTS ${PROJECT_SOURCE_DIR}/sim/include/gdl/sim/simulation.hpp)
  add_library(gdl_viewer_sim src/sim_scene.cpp src/sim_keys.cpp src/sim_window.cpp)
  target_link_libraries(gdl_viewer_sim PUBLIC gdl_viewer gdl_sim)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/CMakeLists.txt)
  add_subdirectory(plugin)
endif()
