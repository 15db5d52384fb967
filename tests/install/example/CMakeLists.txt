# A GL program built against an installed softgl through its CMake package (tests/install).
cmake_minimum_required(VERSION 3.25)
project(softgl_install_example LANGUAGES C)
find_package(softgl 0.1 REQUIRED)
add_executable(example main.c)
target_link_libraries(example PRIVATE softgl::softgl)
add_executable(example_static main.c)  # the self-contained libsoftgl.a
target_link_libraries(example_static PRIVATE softgl::softgl_static)
