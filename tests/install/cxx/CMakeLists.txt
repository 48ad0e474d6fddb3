# A C++ project using the installed ffraster package (tests/install_test.sh configures it with
# -DCMAKE_PREFIX_PATH=<the prefix>).
cmake_minimum_required(VERSION 3.25)
project(ffraster_cxx_consumer LANGUAGES CXX)
find_package(ffraster 0.1 REQUIRED COMPONENTS cxx)
add_executable(cxx_consumer main.cpp)
target_link_libraries(cxx_consumer PRIVATE ffraster::ffraster)
