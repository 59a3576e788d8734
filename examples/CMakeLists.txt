add_executable(planar_2r_demo planar_2r_demo.cpp)
target_link_libraries(planar_2r_demo PRIVATE eomgen::runtime eomgen_warnings)
