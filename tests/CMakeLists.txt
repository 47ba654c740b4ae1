# Unit tests live beside the code they test (core/<layer>/name_test.cpp); each
# layer gets its own test binary so it can be built and run alone.
include(GoogleTest)

function(reyes_layer_tests name library)
  set(sources)
  foreach(dir ${ARGN})
    file(GLOB dir_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/${dir}/*_test.cpp)
    list(APPEND sources ${dir_tests})
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    NETREYES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NETREYES_SHARED_SCENES="${PROJECT_SOURCE_DIR}/../shared/scenes")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

reyes_layer_tests(base_tests reyes_base util)
reyes_layer_tests(rib_tests reyes_rib rib)
reyes_layer_tests(geometry_tests reyes_geometry geometry)
reyes_layer_tests(shading_tests reyes_shading shading)
reyes_layer_tests(ri_tests reyes_ri ri)
reyes_layer_tests(render_tests reyes_core scene render film io)

# The reyes command end to end.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME cli COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/cli_test.py
         $<TARGET_FILE_DIR:reyes> ${PROJECT_SOURCE_DIR})

# The error-versus-time benchmark's reference math (exact disk, polygon,
# sphere and layer images; filters; metrics) against independent computations.
add_test(NAME bench_reference_math
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench/error_vs_time.py --self-test)
set_tests_properties(bench_reference_math PROPERTIES TIMEOUT 60)
