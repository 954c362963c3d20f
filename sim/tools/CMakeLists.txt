# aquasim: the simulation's command (a thin main over gdl::sim::run_headless).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# aquasim's outputs are written atomically through gdl/output_file.hpp
# (OutputSet); recorded walks through the converters' glTF writer.
target_link_libraries(gdl_sim PRIVATE gdl_converters nlohmann_json::nlohmann_json)

add_executable(aquasim aquasim.cpp)
target_link_libraries(aquasim PRIVATE gdl_sim CLI11::CLI11)
