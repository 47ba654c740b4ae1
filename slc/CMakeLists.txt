# reyes-slc: the Shading Language compiler.
add_executable(reyes-slc main.cpp)
target_link_libraries(reyes-slc PRIVATE reyes_sl)
if(CLI11_FOUND)
  target_link_libraries(reyes-slc PRIVATE CLI11::CLI11)
endif()
