# The standard shaders (RISpec 3.2 Appendix A) as Shading Language source,
# compiled by reyes-slc at build time into build/shaders/, and built into
# the programs as the library reyes_stdlib (core/stdlib).
file(GLOB stdlib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sl)
set(stdlib_outputs)
set(stdlib_names)
foreach(src ${stdlib_sources})
  get_filename_component(name ${src} NAME_WE)
  set(out ${CMAKE_BINARY_DIR}/shaders/${name}.slb)
  add_custom_command(OUTPUT ${out}
                     COMMAND reyes-slc -o ${out} ${src}
                     DEPENDS reyes-slc ${src}
                     COMMENT "reyes-slc ${name}.sl")
  list(APPEND stdlib_outputs ${out})
  list(APPEND stdlib_names ${name})
endforeach()
add_custom_target(reyes_stdlib_shaders ALL DEPENDS ${stdlib_outputs})

# The compiled shaders as byte arrays (embed_shaders.cmake), and the code
# that serves them (core/stdlib). Defined here, beside the rule that makes
# its generated source.
set(embedded ${CMAKE_BINARY_DIR}/shaders/embedded_shaders.cpp)
string(REPLACE ";" "," stdlib_names_csv "${stdlib_names}")
add_custom_command(OUTPUT ${embedded}
                   COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} -DDIR=${CMAKE_BINARY_DIR}/shaders
                           -DNAMES=${stdlib_names_csv} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
                   DEPENDS ${stdlib_outputs} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
                   COMMENT "embedding the standard shaders")
file(GLOB stdlib_code CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/stdlib/*.cpp)
list(FILTER stdlib_code EXCLUDE REGEX "_test\\.cpp$")
add_library(reyes_stdlib STATIC ${stdlib_code} ${embedded})
target_include_directories(reyes_stdlib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reyes_stdlib PUBLIC reyes_sl)
# The .slb files are made by reyes_stdlib_shaders alone, before this target:
# two targets sharing their rules would run reyes-slc for one file twice at
# once in a parallel build, and one of the two writes fails.
add_dependencies(reyes_stdlib reyes_stdlib_shaders)
