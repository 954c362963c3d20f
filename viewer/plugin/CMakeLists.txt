# osgdb_gdl: the osgDB plugin. OSG loads "osgdb_EXT.so" for a file's
# extension from OSG_LIBRARY_PATH (each entry, and its osgPlugins-3.6.5/)
# and its own plugin directory. The build puts it in
# build/lib/osgPlugins-3.6.5/, so OSG_LIBRARY_PATH=build/lib finds it; the
# same object is also named osgdb_assembly.so, because OSG asks for the
# plugin of ".assembly" by that name.
set(GDL_OSG_PLUGIN_DIR "osgPlugins-${OPENSCENEGRAPH_VERSION}")
add_library(osgdb_gdl MODULE osgdb_gdl.cpp)
target_link_libraries(osgdb_gdl PRIVATE gdl_viewer)
set_target_properties(osgdb_gdl PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/${GDL_OSG_PLUGIN_DIR})
add_custom_command(TARGET osgdb_gdl POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink osgdb_gdl.so osgdb_assembly.so
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/lib/${GDL_OSG_PLUGIN_DIR})

include(GNUInstallDirs)
# The plugin's texture decoding is the module gdl_osg_images, which it looks
# for beside itself first (gdl/runtime_module.hpp): installed there too (OSG
# loads only files named osgdb_*).
install(TARGETS osgdb_gdl gdl_osg_images LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/${GDL_OSG_PLUGIN_DIR})
install(CODE "execute_process(COMMAND ${CMAKE_COMMAND} -E create_symlink osgdb_gdl.so
  \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/${GDL_OSG_PLUGIN_DIR}/osgdb_assembly.so)")
