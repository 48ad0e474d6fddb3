# A C project using the installed libffraster-gl alone (tests/install_test.sh configures it with
# -DCMAKE_PREFIX_PATH=<the prefix>): the gl component needs no C++ dependency.
cmake_minimum_required(VERSION 3.25)
project(ffraster_gl_consumer LANGUAGES C)
find_package(ffraster 0.1 REQUIRED COMPONENTS gl)
add_executable(gl_consumer main.c)
target_link_libraries(gl_consumer PRIVATE ffraster::gl)
