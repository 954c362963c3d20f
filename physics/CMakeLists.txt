# gdl_physics: the kinematic walk under MuJoCo 2.2.2 (Debian libmujoco-dev).
# MuJoCo's CMake package names the qhull headers (libqhull-dev) among its own.
find_package(mujoco REQUIRED)

find_package(nlohmann_json 3 REQUIRED)

add_library(gdl_physics src/mujoco_walk.cpp src/physics_run.cpp src/terrain_field.cpp)
target_include_directories(gdl_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gdl_physics PUBLIC gdl_assembly gdl_sim
  PRIVATE gdl_converters mujoco::mujoco nlohmann_json::nlohmann_json)
