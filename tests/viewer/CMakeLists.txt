# The viewer's tests: the builder's graph (no display), headless pictures
# against tests/viewer/reference/ (each test process starts its own Xvfb;
# exit 77 = skipped when OpenGL cannot start), gdlview's command line, and
# osgconv through the osgdb_gdl plugin.
if(NOT TARGET gdl_viewer)
  return()
endif()
gdl_add_test(NAME viewer_builder_test SOURCES builder_test.cpp drawn_frames_test.cpp LIBS gdl_viewer
  LABELS viewer)
gdl_add_test(NAME viewer_screenshot_test SOURCES screenshot_test.cpp support.cpp
  LIBS gdl_viewer LABELS viewer TIMEOUT 600)
set_tests_properties(viewer_screenshot_test PROPERTIES SKIP_RETURN_CODE 77)
if(TARGET gdl2gltf)
  add_dependencies(viewer_screenshot_test gdl2gltf)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cpp)
  gdl_add_test(NAME viewer_cli_test SOURCES cli_test.cpp support.cpp LIBS gdl_viewer gdl_test_support
    LABELS viewer TIMEOUT 600)
  set_tests_properties(viewer_cli_test PROPERTIES SKIP_RETURN_CODE 77)
  add_dependencies(viewer_cli_test gdlview osgdb_gdl)
  target_compile_definitions(viewer_cli_test PRIVATE CMAKE_COMMAND="${CMAKE_COMMAND}")
endif()
# gdlview's keys through the handlers its window installs, on a real view
# (the window's classes are the library's internals, viewer/src).
gdl_add_test(NAME viewer_gdlview_keys_test SOURCES gdlview_keys_test.cpp support.cpp
  LIBS gdl_viewer LABELS viewer TIMEOUT 600)
target_include_directories(viewer_gdlview_keys_test PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)
set_tests_properties(viewer_gdlview_keys_test PROPERTIES SKIP_RETURN_CODE 77)
if(TARGET gdl_viewer_sim AND TARGET aquasim)
  gdl_add_test(NAME viewer_sim_screenshot_test SOURCES sim_screenshot_test.cpp support.cpp
    LIBS gdl_viewer gdl_test_support LABELS viewer TIMEOUT 600)
  set_tests_properties(viewer_sim_screenshot_test PROPERTIES SKIP_RETURN_CODE 77)
  add_dependencies(viewer_sim_screenshot_test aquasim gdl2gltf)
  # The keys of aquasim's window through its own handler on a real view. The
  # window's classes are the library's internals (viewer/src).
  gdl_add_test(NAME viewer_sim_keys_test SOURCES sim_keys_test.cpp support.cpp
    LIBS gdl_viewer_sim LABELS viewer TIMEOUT 600)
  target_include_directories(viewer_sim_keys_test PRIVATE ${PROJECT_SOURCE_DIR}/viewer/src)
  set_tests_properties(viewer_sim_keys_test PROPERTIES SKIP_RETURN_CODE 77)
endif()
