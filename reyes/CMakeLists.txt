# The progress bar is shared with reyes-dispatch.
add_library(reyes_progress STATIC progress_bar.cpp)
target_include_directories(reyes_progress PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(reyes main.cpp)
reyes_program(reyes)
target_link_libraries(reyes PRIVATE reyes_core reyes_progress)
# Procedural "DynamicLoad" plug-ins call the Ri functions of include/ri.h.
reyes_export_ri_c_interface(reyes)
if(CLI11_FOUND)
  target_link_libraries(reyes PRIVATE CLI11::CLI11)
endif()
