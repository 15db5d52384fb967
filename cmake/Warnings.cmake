# softgl_warnings: the warning set every softgl target builds with.
add_library(softgl_warnings INTERFACE)
target_compile_options(softgl_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wcast-align -Woverloaded-virtual -Wno-missing-field-initializers>)
# softgl_opt: optimisation settings shared by all targets. No -march: SIMD paths are chosen at
# run time (docs/ARCHITECTURE.md), so binaries run on any x86-64.
add_library(softgl_opt INTERFACE)
target_compile_options(softgl_opt INTERFACE $<$<CONFIG:Release>:-O2>)
