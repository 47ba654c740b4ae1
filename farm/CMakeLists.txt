# What the render server and the dispatcher share: message framing, tile
# codec, content hashes, CURVE keys and the ZAP handler, socket options.
find_package(cppzmq REQUIRED)
file(GLOB farm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER farm_sources EXCLUDE REGEX "_test\\.cpp$")
add_library(reyes_farm STATIC ${farm_sources})
target_include_directories(reyes_farm PUBLIC ${PROJECT_SOURCE_DIR})
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
# The renderer without image output: servers never load OpenImageIO.
target_link_libraries(reyes_farm PUBLIC reyes_render reyes_proto cppzmq PRIVATE PkgConfig::SODIUM)
