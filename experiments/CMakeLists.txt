# gdl_experiments: `aquasim sweep` and `aquasim report`. A sweep runs aquasim
# as one process per run (locally, through GNU parallel or on a Slurm
# cluster) and collects their summaries; a report draws the comparisons. It
# knows the simulation only through aquasim's command line and summaries, so
# it does not link gdl_sim.
# Specs in TOML (toml++ keeps each value's line) or JSON, plans and summaries
# in JSON, and the sweep/report options.
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

file(GLOB _gdl_experiments_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gdl_experiments ${_gdl_experiments_sources})
target_include_directories(gdl_experiments
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gdl_experiments
  PUBLIC gdl_parser
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11)
