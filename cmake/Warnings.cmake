# softgl_warnings: the warning set every softgl target builds with.
add_library(softgl_warnings INTERFACE)
target_compile_options(softgl_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wcast-align -Woverloaded-virtual -Wno-missing-field-initializers>)
# softgl_opt: optimisation settings shared by all targets. No -march: SIMD paths are chosen at
# run time (docs/ARCHITECTURE.md), so binaries run on any x86-64.
add_library(softgl_opt INTERFACE)
# Targets with the property SOFTGL_HOT (the modules that run per vertex and per fragment:
# shader, raster, gl) build with -O3: measured 10-20% faster on the issue #5 benchmark than
# -O2, with the same pixels (GCC reassociates or contracts floating point at no -O level under
# -std=c++20). The rest stays at -O2, where GCC 12 gives no false -Wrestrict warnings on
# std::string code (GCC PR 105329). The property is read on the target being compiled.
target_compile_options(softgl_opt INTERFACE
  $<$<CONFIG:Release>:$<IF:$<BOOL:$<TARGET_PROPERTY:SOFTGL_HOT>>,-O3,-O2>>)
