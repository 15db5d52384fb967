// SPDX-License-Identifier: MIT
#include "shader/builtin_programs.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "shader/builtin_lanes.h"
#include "util/simd_target.h"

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

// The build util/simd_target.h selects of a function the lane builds define (the scalar target
// has no build of its own here: the vector build's IEEE lane operations are its reference).
template <typename Fn>
Fn selectBuild(Fn vector, [[maybe_unused]] Fn avx2, [[maybe_unused]] Fn avx512) {
#if SGL_HAVE_X86_BUILDS
    switch (simdTarget()) {
        case SimdTarget::Scalar:
        case SimdTarget::Vector:
            break;
        case SimdTarget::Avx2:
            return avx2;
        case SimdTarget::Avx512:
            return avx512;
    }
#endif
    return vector;
}
#if SGL_HAVE_X86_BUILDS
#define SGL_LANE_BUILDS(fn) simd_vector::fn, simd_avx2::fn, simd_avx512::fn
#else
#define SGL_LANE_BUILDS(fn) simd_vector::fn, simd_vector::fn, simd_vector::fn
#endif

static_assert(sizeof(mat4) == 16 * sizeof(float) && sizeof(mat3) == 9 * sizeof(float),
              "matrices are column-major floats");

// A built-in vertex stage on a batch: its uniforms and attributes as the lanes read them, then
// the lanes of one build.
void shadeBatch(VertexStage stage, const Transforms& xf, const PointLight* light, const vec3* ka,
                const vec3* kd, const VertexAttribs& in, const uint32_t* indices, int count,
                VertexOut* out) {
    VertexLaneInput u;
    std::memcpy(u.clipFromObject, &xf.clipFromObject, sizeof u.clipFromObject);
    std::memcpy(u.eyeFromObject, &xf.eyeFromObject, sizeof u.eyeFromObject);
    std::memcpy(u.eyeNormalFromObject, &xf.eyeNormalFromObject, sizeof u.eyeNormalFromObject);
    if (light) {
        for (int c = 0; c < 3; ++c) u.lightPosition[c] = light->positionEye[c];
        u.lightIntensity = light->intensity;
    }
    if (ka && kd)
        for (int c = 0; c < 3; ++c) u.ka[c] = (*ka)[c], u.kd[c] = (*kd)[c];
    VertexLaneBatch batch;
    fetchLanes<4>(in.attrib[attrib::Position], indices, count, batch.position);
    if (stage != VertexStage::Position)
        fetchLanes<3>(in.attrib[attrib::Normal], indices, count, batch.normal);
    selectBuild(SGL_LANE_BUILDS(vertexLanes))(stage, u, batch, count, out);
}

}  // namespace

template <int Components>
void fetchLanes(const AttribArray& a, const uint32_t* indices, int count,
                float (*out)[MaxVertexBatch]) {
    // Float arrays of at least Components - 1 components (positions of 3 or 4, normals of 3),
    // read with fixed-size copies: what fetch() returns for them, without its per-vertex
    // branches and variable-length copy.
    if (a.data && a.type == AttribType::Float && a.size >= Components - 1 && a.size <= 4) {
        const size_t step = a.stride != 0 ? size_t(a.stride) : size_t(a.size) * sizeof(float);
        const auto* base = static_cast<const unsigned char*>(a.data);
        constexpr float Missing = Components == 4 ? 1.0f : 0.0f;  // fetch()'s (0, 0, 0, 1)
        const bool full = a.size >= Components;
        for (int k = 0; k < MaxVertexBatch; ++k) {
            const unsigned char* p = base + size_t(indices[k < count ? k : 0]) * step;
            float v[Components];
            std::memcpy(v, p, (Components - 1) * sizeof(float));
            if (full)
                std::memcpy(v + Components - 1, p + (Components - 1) * sizeof(float),
                            sizeof(float));
            else
                v[Components - 1] = Missing;
            for (int c = 0; c < Components; ++c) out[c][k] = v[c];
        }
        return;
    }
    for (int k = 0; k < MaxVertexBatch; ++k) {
        const vec4 v = a.fetch(indices[k < count ? k : 0]);
        for (int c = 0; c < Components; ++c) out[c][k] = v[c];
    }
}
template void fetchLanes<3>(const AttribArray&, const uint32_t*, int, float (*)[MaxVertexBatch]);
template void fetchLanes<4>(const AttribArray&, const uint32_t*, int, float (*)[MaxVertexBatch]);

void litVertices(const LitVertexInput& in, const VertexLaneBatch& batch, int count,
                 VertexOut* out) {
    selectBuild(SGL_LANE_BUILDS(litVertexLanes))(in, batch, count, out);
}

void ConstantColorProgram::vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                                    VertexOut* out) const {
    shadeBatch(VertexStage::Position, xf, nullptr, nullptr, nullptr, in, indices, count, out);
}
void GouraudLambertProgram::vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                                     VertexOut* out) const {
    shadeBatch(VertexStage::Lambert, xf, &light, &ka, &kd, in, indices, count, out);
}
void BlinnPhongProgram::vertices(const VertexAttribs& in, const uint32_t* indices, int count,
                                 VertexOut* out) const {
    shadeBatch(VertexStage::Phong, xf, nullptr, nullptr, nullptr, in, indices, count, out);
}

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

void BlinnPhongProgram::fragment(FragmentQuad& quad) const {
    selectBuild(SGL_LANE_BUILDS(blinnPhongQuads))(*this, &quad, 1);
}
void BlinnPhongProgram::fragmentQuads(FragmentQuad* quads, int count) const {
    selectBuild(SGL_LANE_BUILDS(blinnPhongQuads))(*this, quads, count);
}
bool BlinnPhongProgram::fragmentQuadsRgba8(FragmentQuad* quads, int count,
                                           uint32_t (*rgba)[4]) const {
    selectBuild(SGL_LANE_BUILDS(blinnPhongQuadsRgba8))(*this, quads, count, rgba);
    return true;
}

void BlinnPhongProgram::fragmentLanesRgba8(const FragmentLanes& lanes, uint32_t* rgba) const {
    selectBuild(SGL_LANE_BUILDS(blinnPhongLanesRgba8))(*this, lanes, rgba);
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
