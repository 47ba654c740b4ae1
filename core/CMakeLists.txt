# The REYES library, one static library per layer so each can be built and
# tested on its own. reyes_core links them all. Tests (*_test.cpp) sit beside
# the code and are collected per layer in tests/CMakeLists.txt.
function(reyes_layer name)
  set(sources)
  foreach(dir ${ARGN})
    if(dir MATCHES "\\.cpp$")
      list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    else()
      file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
      list(APPEND sources ${dir_sources})
    endif()
  endforeach()
  list(FILTER sources EXCLUDE REGEX "_test\\.cpp$")
  # io/<name>_writer.cpp are the image file modules libreyes_<name>.so, below.
  list(FILTER sources EXCLUDE REGEX "/io/(exr|tiff|png|oiio)_writer\\.cpp$")
  # texture/oiio_texture_module.cpp and geometry/osd_subdivision_module.cpp
  # are the modules libreyes_texture.so and libreyes_subdivision.so, below.
  list(FILTER sources EXCLUDE REGEX "/(texture/oiio_texture|geometry/osd_subdivision)_module\\.cpp$")
  # The graphics state's plain values (scene/params.cpp, scene/basis.cpp, scene/solid.cpp)
  # belong to reyes_base, below geometry and shading, not to reyes_render.
  if(NOT name STREQUAL "reyes_base")
    list(FILTER sources EXCLUDE REGEX "/scene/(params|basis|solid)\\.cpp$")
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
  target_link_libraries(${name} PUBLIC glm::glm)
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
endfunction()

# Diagnostics, file locations, parameter lists, basis matrices.
reyes_layer(reyes_base util scene/params.cpp scene/basis.cpp scene/solid.cpp)
# The RIB lexer and parser: tokens to requests, no graphics state.
reyes_layer(reyes_rib rib)
# zlib inflates gzip-compressed RIB.
find_package(ZLIB REQUIRED)
target_link_libraries(reyes_rib PUBLIC reyes_base PRIVATE ZLIB::ZLIB)
# Primitives, bounds, dicing.
reyes_layer(reyes_geometry geometry)
target_link_libraries(reyes_geometry PUBLIC reyes_base)
# OpenSubdiv (Debian's libosd-dev) evaluates subdivision limit surfaces in
# the module libreyes_subdivision.so, loaded with dlopen by the first
# SubdivisionMesh (geometry/subdivision_module.h): no process loads libosdCPU
# and the OpenMP runtime it needs before main(). Found by hand: its CMake
# package names static libraries Debian does not ship.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/bfr/surface.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
target_link_libraries(reyes_geometry PRIVATE ${CMAKE_DL_LIBS})
add_library(reyes_subdivision_module MODULE geometry/osd_subdivision_module.cpp)
target_include_directories(reyes_subdivision_module PRIVATE ${PROJECT_SOURCE_DIR} ${OPENSUBDIV_INCLUDE_DIR})
target_link_libraries(reyes_subdivision_module PRIVATE ${OPENSUBDIV_CPU_LIBRARY})
set_target_properties(reyes_subdivision_module PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin PREFIX "lib"
                                                          OUTPUT_NAME reyes_subdivision CXX_VISIBILITY_PRESET hidden)
add_dependencies(reyes_geometry reyes_subdivision_module)
# The shader interfaces over grids, and what the shaders share (derivatives,
# the lighting arithmetic, output guards). The shaders are Shading Language
# programs: reyes_sl runs them, reyes_stdlib (shaders/CMakeLists.txt) holds
# the standard ones.
reyes_layer(reyes_shading shading)
target_link_libraries(reyes_shading PUBLIC reyes_geometry)
# Texture lookups, shadow-map filtering and the Make* requests' files. The
# OpenImageIO code is the module libreyes_texture.so, loaded with dlopen on
# the first texture a frame reads or makes (texture/texture_module.h).
reyes_layer(reyes_texture texture)
target_link_libraries(reyes_texture PUBLIC reyes_base PRIVATE ${CMAKE_DL_LIBS})
add_library(reyes_texture_module MODULE texture/oiio_texture_module.cpp)
target_include_directories(reyes_texture_module PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(reyes_texture_module PRIVATE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(reyes_texture_module PRIVATE PkgConfig::OIIO glm::glm)
set_target_properties(reyes_texture_module PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin PREFIX "lib"
                                                      OUTPUT_NAME reyes_texture CXX_VISIBILITY_PRESET hidden)
add_dependencies(reyes_texture reyes_texture_module)
# The Shading Language: preprocessor (libmcpp), compiler, byte-code format and
# the grid interpreter behind the shading interfaces.
find_library(MCPP_LIBRARY mcpp REQUIRED)
find_path(MCPP_INCLUDE_DIR mcpp_lib.h REQUIRED)
reyes_layer(reyes_sl sl)
target_link_libraries(reyes_sl PUBLIC reyes_shading reyes_texture PRIVATE ${MCPP_LIBRARY})
target_include_directories(reyes_sl PRIVATE ${MCPP_INCLUDE_DIR})
# Where the standard shaders (shaders/*.sl) are compiled to at build time.
target_compile_definitions(reyes_sl PRIVATE NETREYES_STANDARD_SHADER_DIR="${CMAKE_BINARY_DIR}/shaders"
                                            NETREYES_VERSION="${PROJECT_VERSION}")
# The RenderMan interface: graphics state, requests to a Scene.
reyes_layer(reyes_ri ri)
target_link_libraries(reyes_ri PUBLIC reyes_rib reyes_geometry reyes_shading reyes_sl reyes_stdlib)
# The RenderMan C interface (include/ri.h) that Procedural "DynamicLoad"
# plug-ins call. Nothing in the renderer calls it, so a program that loads
# plug-ins links it whole and exports its symbols, and only those
# (reyes_export_ri_c_interface): a plug-in links nothing of NetReyes.
reyes_layer(reyes_ri_c ri/c_api)
target_link_libraries(reyes_ri_c PUBLIC reyes_ri)
function(reyes_export_ri_c_interface target)
  target_link_libraries(${target} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,reyes_ri_c>")
  target_link_options(${target} PRIVATE "LINKER:--dynamic-list=${PROJECT_SOURCE_DIR}/core/ri/c_api/ri_exports.map")
endfunction()
# Bucketing, split/dice, hiding, filtering and the film. No image I/O here:
# render servers link this without OpenImageIO, whose couple of hundred
# shared libraries cost each process about 0.2 s of start-up.
reyes_layer(reyes_render scene render film)
# render_rib.cpp drives the RenderMan interface (RiContext), hence reyes_ri.
target_link_libraries(reyes_render PUBLIC reyes_shading reyes_ri PRIVATE TBB::tbb Threads::Threads)
# Image output: the images a Display asks for. Each file format is written by
# a module of its own, libreyes_<name>.so from io/<name>_writer.cpp, loaded
# with dlopen when a frame first writes that format (core/io/image_file_module.h):
# no program loads an image library before main(), and a frame loads only
# the one it writes with.
reyes_layer(reyes_output io)
target_link_libraries(reyes_output PUBLIC reyes_render PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
function(reyes_image_file_module name)
  add_library(reyes_${name} MODULE io/${name}_writer.cpp ${ARGN})
  target_include_directories(reyes_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # Beside the programs, where the loader looks first.
  set_target_properties(reyes_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin PREFIX "lib"
                                                 OUTPUT_NAME reyes_${name} CXX_VISIBILITY_PRESET hidden)
  add_dependencies(reyes_output reyes_${name})
endfunction()
find_package(OpenEXR CONFIG REQUIRED)
find_package(TIFF REQUIRED)
find_package(PNG REQUIRED)
reyes_image_file_module(exr io/coalesced_file.cpp io/zip_chunk_compressor.cpp util/usable_cores.cpp)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
# Only OpenEXR's C library (and Imath's header-only float-to-half), and the two deflaters.
target_link_libraries(reyes_exr PRIVATE OpenEXR::OpenEXRCore PkgConfig::DEFLATE PkgConfig::ISAL)
reyes_image_file_module(tiff)
target_link_libraries(reyes_tiff PRIVATE TIFF::TIFF)
reyes_image_file_module(png)
target_link_libraries(reyes_png PRIVATE PNG::PNG)
# JPEG, and what the others leave to OpenImageIO (about 260 libraries).
reyes_image_file_module(oiio io/image_format.cpp)
target_link_libraries(reyes_oiio PRIVATE PkgConfig::OIIO)

add_library(reyes_core INTERFACE)
target_link_libraries(reyes_core INTERFACE reyes_ri reyes_render reyes_output)
