# A program outside the granflux tree, built against an installed granflux:
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=<granflux prefix> && cmake --build build/example
cmake_minimum_required(VERSION 3.25)
project(granflux_example LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(granflux REQUIRED)
add_executable(fig2_example fig2_example.cpp)
target_link_libraries(fig2_example PRIVATE granflux::coupling)
