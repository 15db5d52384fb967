# Texturing and pixel transfer (issue #4): the sampler against Mesa's llvmpipe
# (softgl_sampler_mesa_test: links OSMesa and softgl_shader only, no softgl GL symbols),
# the sampler's hand-computed cases and the texture / pixel-store / glReadPixels C API through
# softgl's OSMesa context (softgl_texture_api_test).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
softgl_add_test(softgl_sampler_mesa_test SOURCES sampler_mesa_test.cpp
  LIBS softgl_shader softgl_math softgl_util PkgConfig::OSMESA)
