# bench/ (issue #5): softgl against Mesa's llvmpipe, one command (scripts/bench.sh), and
# per-stage microbenchmarks. Peers, each one process per scene so that peak RSS is its own:
#   cpp_bench        softgl's C++ API (sgl::Renderer, built-in programs)
#   gl_bench_softgl  gl_bench.c linked against libsoftgl (softgl's GL API)
#   gl_bench_mesa    gl_bench.c linked against Mesa's libOSMesa (llvmpipe), with GLSL phong
# bench_driver runs them all and writes the table; micro_bench is Google Benchmark.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

set(BENCH_C_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)

# The scene (mesh, camera, light, timing) shared by every peer, compiled once.
add_library(softgl_bench_scene OBJECT bench_scene.c)
set_target_properties(softgl_bench_scene PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_compile_options(softgl_bench_scene PRIVATE ${BENCH_C_WARNINGS})

add_executable(cpp_bench cpp_bench.cpp $<TARGET_OBJECTS:softgl_bench_scene>)
target_link_libraries(cpp_bench PRIVATE softgl_raster softgl_shader softgl_math softgl_util
  softgl_warnings softgl_opt m)

foreach(impl mesa softgl)
  add_executable(gl_bench_${impl} gl_bench.c $<TARGET_OBJECTS:softgl_bench_scene>)
  set_target_properties(gl_bench_${impl} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_compile_options(gl_bench_${impl} PRIVATE ${BENCH_C_WARNINGS})
endforeach()
target_compile_definitions(gl_bench_mesa PRIVATE BENCH_MESA=1)
target_link_libraries(gl_bench_mesa PRIVATE PkgConfig::OSMESA m)
target_link_libraries(gl_bench_softgl PRIVATE softgl_gl_shared m)

add_executable(bench_driver bench_driver.cpp)
target_link_libraries(bench_driver PRIVATE softgl_util softgl_warnings softgl_opt)
add_dependencies(bench_driver cpp_bench gl_bench_mesa gl_bench_softgl)

find_package(benchmark REQUIRED)
add_executable(micro_bench micro_bench.cpp $<TARGET_OBJECTS:softgl_bench_scene>)
target_link_libraries(micro_bench PRIVATE softgl_raster softgl_shader softgl_math softgl_util
  benchmark::benchmark softgl_warnings softgl_opt m)

# Smoke test: every peer and mode once, on a small generated sphere (no assets needed), a
# few frames at 320x240, one and two threads; checks that everything runs, times nothing.
add_test(NAME bench_smoke
  COMMAND bench_driver --bin ${CMAKE_CURRENT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/smoke
          --size 320x240 --threads 1,2 --clear 0 2 1 --mesh sphere-8 sphere:8 0 2 1)
add_test(NAME bench_micro_smoke
  COMMAND micro_bench --benchmark_min_time=0.001 --benchmark_filter=640)
set_tests_properties(bench_smoke bench_micro_smoke PROPERTIES LABELS bench TIMEOUT 120)
# Under ASan the Mesa peer's own allocations kept until exit (libOSMesa, LLVM) would fail it
# as leaks: the same suppressions as the Mesa tests; softgl's code stays checked.
set_tests_properties(bench_smoke PROPERTIES ENVIRONMENT_MODIFICATION
  "LSAN_OPTIONS=string_append::suppressions=${PROJECT_SOURCE_DIR}/tests/mesa/lsan.supp")
