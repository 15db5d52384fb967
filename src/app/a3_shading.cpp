// SPDX-License-Identifier: MIT
// A3 tasks 6 and 7's shading (a3_tasks.h): the skeleton's Lambert and Phong constants with the
// light in world space and normals by the model's inverse-transpose, as the student solutions
// compute them. The built-in programs (shader/builtin_programs.h) light in eye space; for
// A3's rigid view the result is the same up to rounding, but these keep A3's spaces.
#include <algorithm>
#include <cmath>

#include "app/a3_tasks.h"

namespace sgl::a3task {

namespace {

vec3 safeNormalize(const vec3& v) {
    const float l = length(v);
    return l > 0.0f ? v / l : vec3(0.0f, 0.0f, 1.0f);
}

void store3(VertexOut& out, int slot, const vec3& v) {
    out.varyings[slot] = v.x;
    out.varyings[slot + 1] = v.y;
    out.varyings[slot + 2] = v.z;
}

}  // namespace

vec3 a3Shade(const A3Lighting& lighting, const vec3& p, const vec3& n, const vec3& eye,
             bool specular) {
    const vec3 toLight = lighting.lightPosition - p;
    // Inverse-square falloff; r^2 kept away from 0 (a point on the light itself).
    const float r2 = std::max(dot(toLight, toLight), 1e-12f);
    const vec3 l = toLight / std::sqrt(r2);
    const float lambert = std::max(0.0f, dot(n, l));
    vec3 direct = lighting.kd * (lighting.intensity * lambert);
    if (specular && lambert > 0.0f) {
        // Blinn's half vector (the Fall 2024 text asks for Blinn-Phong). The lobe is gated on
        // N.L > 0: a face turned from the light gets no highlight. The bare formula would
        // give one near silhouettes, where V grazes the surface and H can lie within a few
        // degrees of N although the light is behind (N.H^60 up to ~0.8 there).
        const vec3 v = safeNormalize(eye - p);
        const vec3 h = safeNormalize(l + v);
        const float lobe = std::pow(std::max(0.0f, dot(n, h)), lighting.shininess);
        direct += lighting.ks * (lighting.intensity * lobe);
    }
    return lighting.ka + direct / r2;
}

A3Transforms A3Transforms::from(const A3Camera& camera, const mat4& worldFromObject, float aspect) {
    A3Transforms t;
    t.clipFromObject = camera.clipFromModel(worldFromObject, aspect);
    t.worldFromObject = worldFromObject;
    const std::optional<mat3> n = normalMatrix(worldFromObject);
    t.worldNormalFromObject = n ? *n : toMat3(worldFromObject);
    return t;
}

// Positions come from attribute 0 and normals from attribute 1, as for the built-ins.
constexpr int PositionAttrib = 0;
constexpr int NormalAttrib = 1;

VaryingLayout A3LambertProgram::layout() const {
    VaryingLayout l;
    l.count = 3;  // colour
    return l;
}

void A3LambertProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    const vec4 p = in.attrib[PositionAttrib].fetch(index);
    out.gl_Position = xf.clipFromObject * p;
    const vec3 pWorld(xf.worldFromObject * p);
    const vec3 nWorld =
        safeNormalize(xf.worldNormalFromObject * vec3(in.attrib[NormalAttrib].fetch(index)));
    store3(out, 0, a3Shade(lighting, pWorld, nWorld, vec3(0.0f), false));
}

void A3LambertProgram::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i) quad.gl_FragColor[i] = vec4(quad.varying3(0, i), 1.0f);
}

VaryingLayout A3BlinnPhongProgram::layout() const {
    VaryingLayout l;
    l.count = 6;  // world position, world normal
    return l;
}

void A3BlinnPhongProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    const vec4 p = in.attrib[PositionAttrib].fetch(index);
    out.gl_Position = xf.clipFromObject * p;
    store3(out, 0, vec3(xf.worldFromObject * p));
    store3(out, 3, xf.worldNormalFromObject * vec3(in.attrib[NormalAttrib].fetch(index)));
}

void A3BlinnPhongProgram::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i) {
        const vec3 n = safeNormalize(quad.varying3(3, i));
        quad.gl_FragColor[i] =
            vec4(a3Shade(lighting, quad.varying3(0, i), n, eyeWorld, true), 1.0f);
    }
}

}  // namespace sgl::a3task
