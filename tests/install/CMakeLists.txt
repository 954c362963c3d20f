# `cmake --install`: the installed tree works on its own, moved, from
# anywhere (README, "Installing").
set(_installed gdlinfo gdlfmt gdl2gltf gdl_terrain_gen gdl_osg_images gdl_assimp_writer)
foreach(_target aquasim gdlview osgdb_gdl)
  if(TARGET ${_target})
    list(APPEND _installed ${_target})
  endif()
endforeach()
gdl_add_test(NAME install_test
  SOURCES install_test.cpp
  LIBS gdl_test_support gdl_parser
  LABELS install cli TIMEOUT 300)
# The Python module (python/, configured after tests/) is tried where the
# interpreter can load it: not in a sanitizer build (its runtime would have
# to come first in python3).
# OSG's osgconv (Debian's openscenegraph) tries the installed osgDB plugin,
# in LIBDIR/osgPlugins-VERSION/ (viewer/plugin).
find_program(GDL_OSGCONV osgconv)
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB)
set(_sanitized 0)
if(GDL_SANITIZE OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(_sanitized 1)
endif()
target_compile_definitions(install_test PRIVATE
  CMAKE_EXE="${CMAKE_COMMAND}"
  GDL2GLTF_EXE="$<TARGET_FILE:gdl2gltf>"
  GDL_INSTALL_BINDIR="${CMAKE_INSTALL_BINDIR}"
  GDL_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
  GDL_OSG_PLUGIN_DIR="osgPlugins-${OPENSCENEGRAPH_VERSION}"
  GDL_HAS_OSGCONV=$<BOOL:${GDL_OSGCONV}>
  GDL_INSTALL_MODULE_SUBDIR="${GDL_INSTALL_MODULE_SUBDIR}"
  GDL_INSTALL_DATA_SUBDIR="${GDL_INSTALL_DATA_SUBDIR}"
  GDL_HAS_AQUASIM=$<BOOL:$<TARGET_EXISTS:aquasim>>
  GDL_PYTHON_TRIED=$<AND:$<TARGET_EXISTS:aquasim_python>,$<NOT:${_sanitized}>>)
add_dependencies(install_test ${_installed})
