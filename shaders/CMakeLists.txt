# The standard shaders (RISpec 3.2 Appendix A) as Shading Language source,
# compiled by reyes-slc at build time into build/shaders/.
file(GLOB stdlib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.sl)
set(stdlib_outputs)
foreach(src ${stdlib_sources})
  get_filename_component(name ${src} NAME_WE)
  set(out ${CMAKE_BINARY_DIR}/shaders/${name}.slb)
  add_custom_command(OUTPUT ${out}
                     COMMAND reyes-slc -o ${out} ${src}
                     DEPENDS reyes-slc ${src}
                     COMMENT "reyes-slc ${name}.sl")
  list(APPEND stdlib_outputs ${out})
endforeach()
add_custom_target(reyes_stdlib_shaders ALL DEPENDS ${stdlib_outputs})
