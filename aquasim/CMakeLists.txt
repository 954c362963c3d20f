# aquasim: the program. A thin main that wires the libraries together: the
# simulation (gdl_sim) for --headless, the experiments (gdl_experiments) for
# `aquasim sweep|report`, and, when the viewer is built, its window
# (gdl_viewer_sim). No library depends on this folder.
find_package(CLI11 REQUIRED)

add_executable(aquasim aquasim.cpp)
target_link_libraries(aquasim PRIVATE gdl_sim gdl_physics gdl_experiments CLI11::CLI11)
install(TARGETS aquasim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# With the viewer built, aquasim without --headless opens the window.
if(TARGET gdl_viewer_sim)
  target_link_libraries(aquasim PRIVATE gdl_viewer_sim)
  target_compile_definitions(aquasim PRIVATE AQUASIM_WINDOW=1)
endif()
