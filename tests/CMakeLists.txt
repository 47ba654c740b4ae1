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
# The subdivision tests check the limit surfaces against OpenSubdiv's Far
# (the renderer reaches OpenSubdiv only through libreyes_subdivision.so).
target_include_directories(geometry_tests PRIVATE ${OPENSUBDIV_INCLUDE_DIR})
target_link_libraries(geometry_tests PRIVATE ${OPENSUBDIV_CPU_LIBRARY})
reyes_layer_tests(shading_tests reyes_shading shading)
reyes_layer_tests(texture_tests reyes_texture texture)
# The texture tests make their images through OpenImageIO.
target_link_libraries(texture_tests PRIVATE PkgConfig::OIIO)
reyes_layer_tests(sl_tests reyes_sl sl)
if(TARGET sl_tests)
  target_compile_definitions(sl_tests PRIVATE NETREYES_SHADER_DIR="${CMAKE_BINARY_DIR}/shaders")
  add_dependencies(sl_tests reyes_stdlib_shaders)
endif()
# The standard library's shaders (core/stdlib) against their formulas.
reyes_layer_tests(stdlib_tests reyes_stdlib stdlib)
reyes_layer_tests(ri_tests reyes_ri ri)
# The C interface (include/ri.h) and the DynamicLoad plug-ins of tests/plugins.
enable_language(C)
set(test_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
foreach(plugin spheres_plugin broken_plugin unresolved_plugin)
  add_library(${plugin} MODULE plugins/${plugin}.c)
  target_include_directories(${plugin} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  set_target_properties(${plugin} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir})
endforeach()
reyes_layer_tests(ri_c_tests reyes_ri ri/c_api)
reyes_export_ri_c_interface(ri_c_tests)
target_compile_definitions(ri_c_tests PRIVATE NETREYES_TEST_PLUGIN_DIR="${test_plugin_dir}")
add_dependencies(ri_c_tests spheres_plugin broken_plugin unresolved_plugin)
reyes_layer_tests(render_tests reyes_core scene render film io)
reyes_export_ri_c_interface(render_tests)
target_compile_definitions(render_tests PRIVATE NETREYES_TEST_PLUGIN_DIR="${test_plugin_dir}")
add_dependencies(render_tests spheres_plugin)
# io_test_util.h reads images back through OpenImageIO; the EXR module's
# chunk compressor is tested with its two deflaters.
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
target_link_libraries(render_tests PRIVATE PkgConfig::OIIO PkgConfig::DEFLATE PkgConfig::ISAL)
# The gzip tests compress their input with zlib.
find_package(ZLIB REQUIRED)
target_link_libraries(rib_tests PRIVATE ZLIB::ZLIB)
target_link_libraries(render_tests PRIVATE ZLIB::ZLIB)

# The reyes command end to end.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME cli COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/cli_test.py
         $<TARGET_FILE_DIR:reyes> ${PROJECT_SOURCE_DIR})

# Hostile input (a 50 MB name, 200,000 open blocks, a 30-million-number
# Polygon): the bytes on stderr and the peak memory of each run.
add_test(NAME hostile_input COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/hostile_input_test.py
         $<TARGET_FILE_DIR:reyes>)
set_tests_properties(hostile_input PROPERTIES TIMEOUT 300)

# Debian's python3 runs the tests that need its packages (python3-zmq,
# python3-yaml): the first python3 on PATH may be another installation.
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SYSTEM_PYTHON3)
  set(SYSTEM_PYTHON3 ${Python3_EXECUTABLE})
endif()

# reyes-slc end to end.
add_test(NAME slc COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/integration/slc_test.py
         $<TARGET_FILE_DIR:reyes-slc>)
set_tests_properties(slc PROPERTIES TIMEOUT 120)

# The standard library built into reyes is the one reyes-slc compiles: the
# demo and the sphere benchmark render the same bytes either way.
add_test(NAME sl_stdlib COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/sl_stdlib_test.py
         $<TARGET_FILE_DIR:reyes> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/shaders)
set_tests_properties(sl_stdlib PROPERTIES TIMEOUT 600)

# The deployment files (systemd, Slurm, Kubernetes, Docker) against the binaries.
add_test(NAME deploy_files COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/deploy_files_test.py
         $<TARGET_FILE_DIR:reyes> ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_files PROPERTIES TIMEOUT 60)

# render.sbatch on a real one-node Slurm cluster (deploy/slurm/local-cluster.sh);
# "Skipped" with the reason where one cannot start (not root, no packages).
add_test(NAME slurm COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/slurm_test.py
         $<TARGET_FILE_DIR:reyes-dispatch> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# The farm across network namespaces on a bridge: a link cut mid-frame, and
# tc netem latency and loss where the kernel has it ("Skipped", with the
# reason, where namespaces cannot be made).
add_test(NAME network COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/network_test.py
         $<TARGET_FILE_DIR:reyes-dispatch> ${PROJECT_SOURCE_DIR})
set_tests_properties(network PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# The render farm end to end (real processes on loopback). Debian's python3
# (where python3-zmq is installed) runs it; three CTest entries so -j2 splits it.
foreach(group Images Textures ComputedNames Faults BadInput)
  add_test(NAME farm_${group} COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/farm_test.py
           $<TARGET_FILE_DIR:reyes-dispatch> ${PROJECT_SOURCE_DIR} ${group})
  set_tests_properties(farm_${group} PROPERTIES TIMEOUT 240)
endforeach()

# `make demo` (tests/bench/farm_demo.py): its report, images and timeline
# picture, never its speedup.
add_test(NAME demo COMMAND ${SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/integration/demo_test.py
         $<TARGET_FILE_DIR:reyes-dispatch> ${PROJECT_SOURCE_DIR})
set_tests_properties(demo PROPERTIES TIMEOUT 300)

# Farm unit tests: framing and validation, the journal, the scheduler.
file(GLOB farm_unit_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/farm/*_test.cpp
     ${PROJECT_SOURCE_DIR}/dispatcher/*_test.cpp ${PROJECT_SOURCE_DIR}/server/*_test.cpp)
add_executable(farm_tests ${farm_unit_tests})
target_link_libraries(farm_tests PRIVATE reyes_dispatch_lib reyes_server_lib GTest::gtest_main)
gtest_discover_tests(farm_tests DISCOVERY_TIMEOUT 60)

# Numerical stress cases (tests/stress): extreme, degenerate and eye-spanning
# scenes with assertions on the image and the run.
file(GLOB stress_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stress/*_test.cpp)
add_executable(stress_tests ${stress_sources})
target_link_libraries(stress_tests PRIVATE reyes_core GTest::gtest_main)
target_compile_definitions(stress_tests PRIVATE
  NETREYES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NETREYES_SHARED_SCENES="${PROJECT_SOURCE_DIR}/../shared/scenes")
gtest_discover_tests(stress_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# libFuzzer targets for the RIB parser and the RenderMan interface (tests/fuzz,
# a clang project of its own), built by one test and run for a bounded time by
# others over the corpus in tests/fuzz/corpus. New inputs go to the build tree;
# fold interesting ones into the corpus with -merge=1 (see docs/fuzzing.md).
if(NETREYES_FUZZ)
  find_program(NETREYES_FUZZ_CXX NAMES clang++-14 clang++)
  if(NOT NETREYES_FUZZ_CXX)
    message(WARNING "NETREYES_FUZZ: clang++ not found; the fuzz tests are left out (deploy/install-deps.sh installs it)")
  else()
    set(fuzz_dir ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
    add_test(NAME fuzz_build
             COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/fuzz -DBINARY=${fuzz_dir}
                     -DCOMPILER=${NETREYES_FUZZ_CXX} -DEMBEDDED=${CMAKE_BINARY_DIR}/shaders/embedded_shaders.cpp
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/build_fuzzers.cmake)
    set_tests_properties(fuzz_build PROPERTIES FIXTURES_SETUP fuzzers TIMEOUT 900)
    foreach(target rib_fuzzer ri_fuzzer)
      # -max_total_time bounds the run; -timeout fails an input that hangs;
      # -rss_limit_mb and -malloc_limit_mb fail one that allocates without bound.
      add_test(NAME fuzz_${target}
               COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
                       ${fuzz_dir}/${target} -max_total_time=${NETREYES_FUZZ_SECONDS} -timeout=10
                       -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=8192 -print_final_stats=1
                       -artifact_prefix=${fuzz_dir}/${target}- ${fuzz_dir}/${target}-corpus
                       ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
      set_tests_properties(fuzz_${target} PROPERTIES FIXTURES_REQUIRED fuzzers TIMEOUT 300)
      file(MAKE_DIRECTORY ${fuzz_dir}/${target}-corpus)
    endforeach()
    # The Shading Language compiler, over its own corpus of .sl files.
    add_test(NAME fuzz_sl_fuzzer
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
                     ${fuzz_dir}/sl_fuzzer -max_total_time=${NETREYES_FUZZ_SECONDS} -timeout=10
                     -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=8192 -print_final_stats=1
                     -artifact_prefix=${fuzz_dir}/sl_fuzzer- ${fuzz_dir}/sl_fuzzer-corpus
                     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/sl_corpus)
    set_tests_properties(fuzz_sl_fuzzer PROPERTIES FIXTURES_REQUIRED fuzzers TIMEOUT 300)
    file(MAKE_DIRECTORY ${fuzz_dir}/sl_fuzzer-corpus)
  endif()
endif()

# The error-versus-time benchmark's reference math (exact disk, polygon,
# sphere and layer images; filters; metrics) against independent computations.
add_test(NAME bench_reference_math
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench/error_vs_time.py --self-test)
set_tests_properties(bench_reference_math PROPERTIES TIMEOUT 60)
# The start-up benchmark runs end to end, once per case (its numbers are
# reported, not asserted: unit tests hold no timing).
add_test(NAME bench_startup_runs
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench/startup_benchmark.py --runs 1
                 --build ${CMAKE_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/bench_startup)
set_tests_properties(bench_startup_runs PROPERTIES TIMEOUT 120)

# Scene loading as a render server does it, without rendering: run under
# callgrind by bench/load_benchmark.py for instructions per phase.
# The farm's scale model (bench/farm_model.py drives it): the real bucket
# scheduler on a simulated clock.
add_executable(farm_model ${CMAKE_CURRENT_SOURCE_DIR}/bench/farm_model.cpp)
target_link_libraries(farm_model PRIVATE reyes_dispatch_lib)
add_test(NAME bench_farm_model COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench/farm_model_test.py
         $<TARGET_FILE_DIR:farm_model>)
set_tests_properties(bench_farm_model PROPERTIES TIMEOUT 60)
add_executable(load_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/load_bench.cpp)
target_link_libraries(load_bench PRIVATE reyes_core)
