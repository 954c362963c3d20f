# gdl_sim: the Aquarobot walking simulation (terrain, foot placement, legs,
# gaits, the simulation loop). No OpenSceneGraph and no display: the viewer
# drives this library. Sources are globbed so that each helper adds its own
# files without editing this one.
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
# Sweeps (sweep*.cpp, report*.cpp): specs in TOML (toml++ keeps each value's
# line) or JSON, plans and summaries in JSON, and the sweep/report options.
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

file(GLOB _gdl_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gdl_sim ${_gdl_sim_sources})
target_include_directories(gdl_sim
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gdl_sim
  PUBLIC gdl_parser gdl_assembly Eigen3::Eigen
  PRIVATE embree assimp::assimp
          tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(gdl_sim PRIVATE GDL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(gdl_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Tools of the simulation (aquasim, ...), one executable per file.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
