# gdl_sim: the Aquarobot walking simulation, one library in folders by concern
# (sim/README.md names them). No OpenSceneGraph and no display: the viewer
# and the aquasim program (aquasim/) drive this library; the experiments
# (experiments/) run aquasim as processes and do not link it. Sources are
# globbed, each folder's own, so that a new file needs no edit here.
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Collisions of the whole robot (src/collision/): FCL's meshes and distances.
find_package(fcl REQUIRED)

file(GLOB _gdl_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
add_library(gdl_sim ${_gdl_sim_sources})
target_include_directories(gdl_sim
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The run's outputs (src/run/) are written atomically through
# gdl/output_file.hpp (OutputSet), recorded walks through the converters'
# glTF writer, summaries through nlohmann_json.
target_link_libraries(gdl_sim
  PUBLIC gdl_parser gdl_assembly Eigen3::Eigen
  PRIVATE embree assimp::assimp gdl_converters nlohmann_json::nlohmann_json fcl)
set_target_properties(gdl_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
