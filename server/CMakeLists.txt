add_library(reyes_server_lib STATIC batch_scheduling.cpp file_fetcher.cpp frame_feed.cpp render_server.cpp scene_store.cpp shipped_textures.cpp
            texture_cache_pruning.cpp)
target_link_libraries(reyes_server_lib PUBLIC reyes_farm PRIVATE TBB::tbb Threads::Threads)

add_executable(reyes-server main.cpp)
reyes_program(reyes-server)
target_link_libraries(reyes-server PRIVATE reyes_server_lib CLI11::CLI11)
