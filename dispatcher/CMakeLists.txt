add_library(reyes_dispatch_lib STATIC
  bucket_scheduler.cpp farm_dispatcher.cpp farm_stats.cpp farm_timeline.cpp file_shipper.cpp huge_page_heap.cpp
  local_servers.cpp
  scene_package.cpp tile_journal.cpp withheld_files.cpp)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # the journal's CRC-32
# --local servers are forks of the dispatcher running the server's code.
target_link_libraries(reyes_dispatch_lib PUBLIC reyes_farm reyes_output reyes_progress reyes_server_lib
                      PRIVATE PkgConfig::DEFLATE)

add_executable(reyes-dispatch main.cpp)
target_link_libraries(reyes-dispatch PRIVATE reyes_dispatch_lib CLI11::CLI11)
reyes_program(reyes-dispatch)

add_executable(reyes-keygen keygen_main.cpp)
target_link_libraries(reyes-keygen PRIVATE reyes_farm)
