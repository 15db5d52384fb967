add_library(softgl_util STATIC error.cpp string_printf.cpp image.cpp)
target_include_directories(softgl_util PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(softgl_util PUBLIC softgl_warnings softgl_opt PRIVATE PkgConfig::STB)
