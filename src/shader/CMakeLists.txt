add_library(softgl_shader STATIC shader.cpp builtin_programs.cpp texture.cpp)
target_link_libraries(softgl_shader PUBLIC softgl_math softgl_util)
set_target_properties(softgl_shader PROPERTIES SOFTGL_HOT ON)
