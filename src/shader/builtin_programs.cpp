// SPDX-License-Identifier: MIT
#include "shader/builtin_programs.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "util/simd.h"

namespace sgl {

Transforms Transforms::from(const mat4& clipFromEye, const mat4& eyeFromObject) {
    Transforms t;
    t.eyeFromObject = eyeFromObject;
    t.clipFromObject = clipFromEye * eyeFromObject;
    const std::optional<mat3> n = normalMatrix(eyeFromObject);
    t.eyeNormalFromObject = n ? *n : toMat3(eyeFromObject);
    return t;
}

namespace {

vec4 position(const Transforms& xf, const VertexAttribs& in, uint32_t index) {
    return xf.clipFromObject * in.attrib[attrib::Position].fetch(index);
}

void store(VertexOut& out, int slot, const vec3& v) {
    out.varyings[slot] = v.x;
    out.varyings[slot + 1] = v.y;
    out.varyings[slot + 2] = v.z;
}

vec3 safeNormalize(const vec3& v) {
    const float l = length(v);
    return l > 0.0f ? v / l : vec3(0.0f, 0.0f, 1.0f);
}

// Lambert term of a point light: I * max(0, N.L) / r^2 (r clamped away from 0).
float lambert(const PointLight& light, const vec3& pEye, const vec3& n, vec3* lDir = nullptr) {
    const vec3 d = light.positionEye - pEye;
    const float r2 = std::max(dot(d, d), 1e-12f);
    const vec3 l = d / std::sqrt(r2);
    if (lDir) *lDir = l;
    return light.intensity * std::max(0.0f, dot(n, l)) / r2;
}

}  // namespace

void ConstantColorProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    out.gl_Position = position(xf, in, index);
}
void ConstantColorProgram::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i) quad.gl_FragColor[i] = color;
}

VaryingLayout VertexColorProgram::layout() const {
    VaryingLayout l;
    l.count = 4;
    l.set(0, 4, flat ? Interpolation::Flat : Interpolation::Smooth);
    return l;
}
void VertexColorProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    out.gl_Position = position(xf, in, index);
    const vec4 c = in.attrib[attrib::Color].fetch(index);
    for (int k = 0; k < 4; ++k) out.varyings[k] = c[k];
}
void VertexColorProgram::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i) quad.gl_FragColor[i] = quad.varying4(0, i);
}

VaryingLayout GouraudLambertProgram::layout() const {
    VaryingLayout l;
    l.count = 3;
    return l;
}
void GouraudLambertProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    const vec4 p = in.attrib[attrib::Position].fetch(index);
    out.gl_Position = xf.clipFromObject * p;
    const vec3 pEye = vec3(xf.eyeFromObject * p);
    const vec3 n = safeNormalize(xf.eyeNormalFromObject * vec3(in.attrib[attrib::Normal].fetch(index)));
    store(out, 0, ka + kd * lambert(light, pEye, n));
}
void GouraudLambertProgram::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i) quad.gl_FragColor[i] = vec4(quad.varying3(0, i), 1.0f);
}

VaryingLayout BlinnPhongProgram::layout() const {
    VaryingLayout l;
    l.count = 6;  // eye position, eye normal
    return l;
}
void BlinnPhongProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    const vec4 p = in.attrib[attrib::Position].fetch(index);
    out.gl_Position = xf.clipFromObject * p;
    store(out, 0, vec3(xf.eyeFromObject * p));
    store(out, 3, xf.eyeNormalFromObject * vec3(in.attrib[attrib::Normal].fetch(index)));
}
namespace {

// The quad's four lanes at once (util/simd.h), with the operations of the scalar vec3 code in
// the same order (dot products start from 0 as dot() does), so the colours are the ones a
// lane-by-lane loop gives.
using F4 = simd_native::F4;
struct V3 {
    F4 x, y, z;
};
V3 loadVarying3(const FragmentQuad& q, int slot) {
    return {F4::load(q.varyings[slot]), F4::load(q.varyings[slot + 1]),
            F4::load(q.varyings[slot + 2])};
}
F4 dot3(const V3& a, const V3& b) { return F4::splat(0.0f) + a.x * b.x + a.y * b.y + a.z * b.z; }
V3 safeNormalize4(const V3& v) {
    const F4 l = simd_native::sqrt(dot3(v, v));
    const auto ok = l > F4::splat(0.0f);
    return {simd_native::select<float>(ok, v.x / l, F4::splat(0.0f)),
            simd_native::select<float>(ok, v.y / l, F4::splat(0.0f)),
            simd_native::select<float>(ok, v.z / l, F4::splat(1.0f))};
}

// x^n for a whole exponent n <= MaxWholeExponent: binary powering in double, rounded once to
// float. Each double product adds at most 2^-53 relative error and a squaring doubles the
// error it squares, so the double result is within about n * 2^-53 (below 2^-42) of x^n, far
// inside float's half ulp (2^-24): the float is the correctly rounded x^n except for values
// that close to a rounding boundary. (glibc's powf, within 0.82 ulp, can be one ulp off.) Four
// lanes at once in place of four powf calls: 6% off a fill-bound Blinn-Phong frame (the
// bench's small bunny at 1080p, 14.9 -> 14.0 ms). Shininess is usually whole (defaults 40, 60).
constexpr uint32_t MaxWholeExponent = 1024;
F4 powWhole(F4 x, uint32_t n) {
    using D4 = simd_native::D4;
    D4 base = simd_native::convert<double>(x), r = D4::splat(1.0);
    for (;;) {
        if (n & 1) r = r * base;
        n >>= 1;
        if (!n) break;
        base = base * base;
    }
    return simd_native::convert<float>(r);
}

}  // namespace

void BlinnPhongProgram::fragment(FragmentQuad& quad) const {
    using simd_native::max;
    const F4 zero = F4::splat(0.0f);
    const V3 pEye = loadVarying3(quad, 0);
    const V3 n = safeNormalize4(loadVarying3(quad, 3));
    // lambert(): I * max(0, N.L) / r^2 with r^2 clamped away from 0.
    const V3 d{F4::splat(light.positionEye.x) - pEye.x, F4::splat(light.positionEye.y) - pEye.y,
               F4::splat(light.positionEye.z) - pEye.z};
    const F4 r2 = max(dot3(d, d), F4::splat(1e-12f));
    const F4 r = simd_native::sqrt(r2);
    const V3 l{d.x / r, d.y / r, d.z / r};
    const F4 nl = dot3(n, l);
    const F4 intensity = F4::splat(light.intensity);
    const F4 diffuse = intensity * max(zero, nl) / r2;
    const V3 v = safeNormalize4({zero - pEye.x, zero - pEye.y, zero - pEye.z});  // eye at origin
    const V3 h = safeNormalize4({l.x + v.x, l.y + v.y, l.z + v.z});
    const F4 nh = max(zero, dot3(n, h));
    F4 lobe;
    if (shininess >= 0.0f && shininess <= float(MaxWholeExponent) &&
        shininess == std::floor(shininess)) {
        lobe = powWhole(nh, uint32_t(shininess));
    } else {
        float p[4];
        for (int i = 0; i < 4; ++i) p[i] = std::pow(nh[i], shininess);
        lobe = F4::load(p);
    }
    const F4 sp = simd_native::select<float>(nl > zero, intensity * lobe / r2, zero);
    const F4 cr = F4::splat(ka.x) + F4::splat(kd.x) * diffuse + F4::splat(ks.x) * sp;
    const F4 cg = F4::splat(ka.y) + F4::splat(kd.y) * diffuse + F4::splat(ks.y) * sp;
    const F4 cb = F4::splat(ka.z) + F4::splat(kd.z) * diffuse + F4::splat(ks.z) * sp;
    const F4 channels[4] = {cr, cg, cb, F4::splat(1.0f)};
    F4 rgba[4];
    simd_native::transpose4(channels, rgba);
    static_assert(sizeof(vec4) == sizeof(F4::Raw));
    for (int i = 0; i < 4; ++i)
        std::memcpy(static_cast<void*>(&quad.gl_FragColor[i]), &rgba[i].v, sizeof(vec4));
}

void DepthViewProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    out.gl_Position = position(xf, in, index);
}
void DepthViewProgram::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i) {
        float g = quad.gl_FragCoord[i].z;
        if (linearize) {
            // gl_FragCoord.w = 1 / w_clip = 1 / eye distance for a perspective projection.
            const float eyeZ = 1.0f / quad.gl_FragCoord[i].w;
            g = std::clamp((eyeZ - zNear) / (zFar - zNear), 0.0f, 1.0f);
        }
        quad.gl_FragColor[i] = vec4(g, g, g, 1.0f);
    }
}

VaryingLayout NormalViewProgram::layout() const {
    VaryingLayout l;
    l.count = 3;
    return l;
}
void NormalViewProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    out.gl_Position = position(xf, in, index);
    store(out, 0, xf.eyeNormalFromObject * vec3(in.attrib[attrib::Normal].fetch(index)));
}
void NormalViewProgram::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i)
        quad.gl_FragColor[i] = vec4(safeNormalize(quad.varying3(0, i)) * 0.5f + vec3(0.5f), 1.0f);
}

}  // namespace sgl
