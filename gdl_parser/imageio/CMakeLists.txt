# gdl_imageio: decodes texture images through OpenSceneGraph's plugins (SGI
# .rgb/.rgba/.bw/.sgi, PNG, JPEG) and encodes PNG through libpng. The parser
# takes the reader through the gdl::ImageReader interface (image.hpp), so
# gdl_parser itself does not depend on OpenSceneGraph.
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB)
find_package(PNG REQUIRED)

add_library(gdl_imageio
  src/osg_image_reader.cpp
  src/sgi_check.cpp
  src/png_encoder.cpp)
target_include_directories(gdl_imageio
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_include_directories(gdl_imageio SYSTEM PRIVATE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(gdl_imageio PRIVATE ${OPENSCENEGRAPH_LIBRARIES} PNG::PNG Threads::Threads)
