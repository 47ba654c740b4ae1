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

# Debian's python3 runs the tests that need its packages (python3-zmq,
# python3-yaml): the first python3 on PATH may be another installation.
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SYSTEM_PYTHON3)
  set(SYSTEM_PYTHON3 ${Python3_EXECUTABLE})
endif()

# The deployment files (systemd, Slurm, Kubernetes, Docker) against the binaries.
add_test(NAME deploy_files COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/deploy_files_test.py
         $<TARGET_FILE_DIR:reyes> ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_files PROPERTIES TIMEOUT 60)

# The render farm end to end (real processes on loopback). Debian's python3
# (where python3-zmq is installed) runs it; three CTest entries so -j2 splits it.
foreach(group Images Faults BadInput)
  add_test(NAME farm_${group} COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/farm_test.py
           $<TARGET_FILE_DIR:reyes-dispatch> ${PROJECT_SOURCE_DIR} ${group})
  set_tests_properties(farm_${group} PROPERTIES TIMEOUT 240)
endforeach()

# Farm unit tests: framing and validation, the journal, the scheduler.
file(GLOB farm_unit_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/farm/*_test.cpp
     ${PROJECT_SOURCE_DIR}/dispatcher/*_test.cpp ${PROJECT_SOURCE_DIR}/server/*_test.cpp)
add_executable(farm_tests ${farm_unit_tests})
target_link_libraries(farm_tests PRIVATE reyes_dispatch_lib reyes_server_lib GTest::gtest_main)
gtest_discover_tests(farm_tests DISCOVERY_TIMEOUT 60)
