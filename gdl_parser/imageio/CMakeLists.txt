# gdl_imageio: decodes texture images through OpenSceneGraph's plugins (SGI
# .rgb/.rgba/.bw/.sgi, PNG, JPEG) and encodes PNG through libpng. The parser
# takes the reader through the gdl::ImageReader interface (image.hpp), so
# gdl_parser itself does not depend on OpenSceneGraph.
#
# gdl_imageio itself does not link OpenSceneGraph either: the decoding is the
# module gdl_osg_images (libgdl_osg_images.so in the build's modules
# directory), loaded the first time an image is read, so that a conversion
# without textures does not pay OSG's start-up (gdl/runtime_module.hpp).
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB)
find_package(PNG REQUIRED)

gdl_add_module(gdl_osg_images src/osg_images_module.cpp)
target_include_directories(gdl_osg_images PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_include_directories(gdl_osg_images SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(gdl_osg_images PRIVATE ${OPENSCENEGRAPH_LIBRARIES} ${CMAKE_DL_LIBS})

add_library(gdl_imageio
  src/osg_image_reader.cpp
  src/sgi_check.cpp
  src/png_encoder.cpp)
target_include_directories(gdl_imageio
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(gdl_imageio PRIVATE gdl_parser PNG::PNG Threads::Threads)
# Whatever links the reader gets the module built with it.
add_dependencies(gdl_imageio gdl_osg_images)
