# A controller plug-in built only against the installed xquad package:
#   cmake -S examples/custom_controller -B build-lqr -DCMAKE_PREFIX_PATH=<xquad's install prefix>
#   cmake --build build-lqr        # -> build-lqr/libexample_lqr.so
cmake_minimum_required(VERSION 3.20)
project(example_lqr LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(xquad REQUIRED)

add_library(example_lqr MODULE example_lqr.cpp)
target_link_libraries(example_lqr PRIVATE xquad::xquad)
