// SPDX-License-Identifier: MIT
// The per-build entry points of builtin_lanes.inc (one namespace per instruction-set build,
// chosen by builtin_programs.cpp from util/simd_target.h).
#pragma once

#include <cstdint>

#include "shader/shader.h"

namespace sgl {

class BlinnPhongProgram;

/// A whole shininess up to this is raised by exact binary powering: in double, each product
/// adds at most 2^-53 relative error and a squaring doubles the error it squares, so the result
/// is within about n 2^-53 (below 2^-42) of x^n, far inside float's half ulp (2^-24), and the
/// one rounding to float is the correctly rounded x^n except for values that close to a rounding
/// boundary (glibc's powf, within 0.82 ulp, can be one ulp off). Shininess is usually whole.
constexpr uint32_t MaxWholeExponent = 1024;

// Writes gl_FragColor of quads[0 .. count) as BlinnPhongProgram::fragment does.
namespace simd_vector {
void blinnPhongQuads(const BlinnPhongProgram& p, FragmentQuad* quads, int count);
}
namespace simd_avx2 {
void blinnPhongQuads(const BlinnPhongProgram& p, FragmentQuad* quads, int count);
}
namespace simd_avx512 {
void blinnPhongQuads(const BlinnPhongProgram& p, FragmentQuad* quads, int count);
}

}  // namespace sgl
