# gdl_commands: the work of gdlinfo and gdlfmt, so that their mains only read
# options (STYLE.md: the library owns the work). Image decoding comes in
# through the settings: this library does not depend on OpenSceneGraph.
add_library(gdl_commands src/print_info.cpp src/format_files.cpp)
target_include_directories(gdl_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gdl_commands PUBLIC gdl_parser PRIVATE gdl_assembly)
