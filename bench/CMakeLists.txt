# Benchmark programs (bench/README.md): each target is named after its file,
# takes --quick and --json FILE, prints a table and measures its ratio side by
# side in one run. Not tests. The shell benchmarks beside them need no build.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_executable(assembly_posture_bench assembly_posture_bench.cpp)
target_link_libraries(assembly_posture_bench PRIVATE gdl_assembly nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(assembly_posture_bench PRIVATE GDL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TARGET gdl_sim AND TARGET gdl_terrain)
  # OpenSceneGraph is the competitor here only: gdl_sim never links it.
  find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgUtil)
  find_package(embree 3 REQUIRED)
  add_executable(terrain_query_bench terrain_query_bench.cpp)
  target_include_directories(terrain_query_bench SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
  target_link_libraries(terrain_query_bench PRIVATE gdl_sim gdl_terrain embree
    nlohmann_json::nlohmann_json CLI11::CLI11 ${OPENSCENEGRAPH_LIBRARIES})
  # Headless simulation frame rate on a generated 2M-triangle terrain.
  add_executable(sim_fps_bench sim_fps_bench.cpp)
  target_link_libraries(sim_fps_bench PRIVATE gdl_sim gdl_terrain nlohmann_json::nlohmann_json CLI11::CLI11)
endif()

# bench/run: its own programs (tinyobj_parse) and its CTest dry run.
include(${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
