// SPDX-License-Identifier: MIT
// gl::FixedFunctionProgram::vertices (batches of up to 16, in SIMD lanes for the lit
// configuration they cover) against vertex() one vertex at a time, bit for bit, in every SIMD
// build and batch size: positional and directional lights, several lights, attenuation,
// GL_NORMALIZE and GL_RESCALE_NORMAL, a vertex at a light, a light whose factor is 0, eye w of
// 0; unlit with colours to clamp; and the configurations the lanes do not cover (spot light,
// specular, colour material, two sides, fog), which take vertex() itself.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "gl/fixed_function.h"
#include "math/transform.h"
#include "shader/builtin_programs.h"
#include "util/simd_target.h"

namespace sgl {
namespace {

constexpr uint32_t Count = 613;

struct Arrays {
    std::vector<float> position, normal, color;
    VertexAttribs in;
};

// Random vertices around the origin; vertex 5 at light 0 (eye (1, 2, 0.5) under the identity
// model-view), vertex 9 with w = 0 (eye w 0), every 41st with a zero normal.
Arrays makeArrays() {
    Arrays a;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (uint32_t i = 0; i < Count; ++i) {
        float p[4] = {u(rng), u(rng), u(rng) - 2.0f, 1.0f + 0.3f * u(rng)};
        if (i == 5) p[0] = 1.0f, p[1] = 2.0f, p[2] = 0.5f, p[3] = 1.0f;
        if (i == 9) p[3] = 0.0f;
        float n[3] = {u(rng), u(rng), u(rng)};
        if (i % 41 == 3) n[0] = n[1] = n[2] = 0.0f;
        a.position.insert(a.position.end(), p, p + 4);
        a.normal.insert(a.normal.end(), n, n + 3);
        for (int c = 0; c < 4; ++c) a.color.push_back(0.5f + 0.8f * u(rng));  // some clamped
    }
    a.in.vertexCount = Count;
    a.in.attrib[attrib::Position] = {a.position.data(), AttribType::Float, 4};
    a.in.attrib[attrib::Normal] = {a.normal.data(), AttribType::Float, 3};
    a.in.attrib[attrib::Color] = {a.color.data(), AttribType::Float, 4};
    return a;
}

gl::FixedFunctionState litState() {
    gl::FixedFunctionState s;
    s.eyeFromObject = mat4(1.0f);
    s.clipFromObject = perspectiveRadians(0.9f, 1.3f, 0.1f, 50.0f);
    s.texFromObject = mat4(1.0f);
    s.lighting.enabled = true;
    gl::LightSource& l = s.lighting.lights[0];
    l.enabled = true;
    l.position = vec4(1.0f, 2.0f, 0.5f, 1.0f);
    l.diffuse = vec4(0.9f, 0.8f, 0.7f, 1.0f);
    l.ambient = vec4(0.1f, 0.2f, 0.05f, 1.0f);
    l.attenuation[0] = 0.25f;
    l.attenuation[1] = 0.5f;
    l.attenuation[2] = 0.09f;
    s.lighting.front.diffuse = vec4(0.7f, 0.6f, 0.5f, 0.8f);
    s.lighting.front.emission = vec4(0.02f, 0.0f, 0.01f, 1.0f);
    return s;
}

void expectBatchesEqualVertex(const gl::FixedFunctionState& s, const Arrays& a,
                              const std::string& what) {
    const SimdTarget saved = simdTarget();
    const gl::FixedFunctionProgram prog(s);
    const int varyings = prog.layout().count;
    std::vector<uint32_t> order(Count);
    for (uint32_t i = 0; i < Count; ++i) order[i] = (i * 389u) % Count;
    for (SimdTarget t :
         {SimdTarget::Scalar, SimdTarget::Vector, SimdTarget::Avx2, SimdTarget::Avx512}) {
        if (!simdTargetSupported(t)) continue;
        ASSERT_TRUE(setSimdTarget(t));
        for (int batch = 1; batch <= MaxVertexBatch; ++batch) {
            int mismatches = 0;
            for (size_t first = 0; first < Count; first += size_t(batch)) {
                const int n = int(std::min(size_t(batch), Count - first));
                VertexOut got[MaxVertexBatch], want[MaxVertexBatch];
                for (int k = 0; k < n; ++k)
                    for (VertexOut* o : {&got[k], &want[k]}) {
                        o->gl_Position = vec4(-3.0f);
                        for (float& v : o->varyings) v = 0.0f;
                    }
                prog.vertices(a.in, &order[first], n, got);
                for (int k = 0; k < n; ++k) prog.vertex(a.in, order[first + size_t(k)], want[k]);
                for (int k = 0; k < n; ++k)
                    if (std::memcmp(&got[k].gl_Position, &want[k].gl_Position, sizeof(vec4)) != 0 ||
                        std::memcmp(got[k].varyings, want[k].varyings,
                                    sizeof(float) * size_t(varyings)) != 0)
                        ++mismatches;
            }
            EXPECT_EQ(mismatches, 0) << what << ": " << simdTargetName(t) << ", batch " << batch;
        }
    }
    setSimdTarget(saved);
}

TEST(FixedFunctionVertices, BatchesEqualVertex) {
    const Arrays a = makeArrays();
    gl::FixedFunctionState s = litState();
    expectBatchesEqualVertex(s, a, "one positional light");
    s.lighting.normalize = true;
    expectBatchesEqualVertex(s, a, "GL_NORMALIZE");
    s.lighting.normalize = false;
    s.lighting.rescaleNormal = true;
    s.eyeFromObject = translate(vec3(0.2f, -0.1f, -1.0f)) * rotateRadians(0.4f, vec3(1, 1, 0)) *
                      scale(vec3(1.7f));
    expectBatchesEqualVertex(s, a, "GL_RESCALE_NORMAL, a scaling model-view");
    gl::LightSource& l1 = s.lighting.lights[3];
    l1.enabled = true;
    l1.position = vec4(-0.3f, 0.5f, 1.0f, 0.0f);  // directional
    l1.diffuse = vec4(0.3f, 0.3f, 0.6f, 1.0f);
    gl::LightSource& l2 = s.lighting.lights[6];
    l2.enabled = true;
    l2.position = vec4(0.0f, 0.0f, -2.0f, 2.0f);
    l2.diffuse = vec4(1.0f, 0.2f, 0.2f, 1.0f);
    l2.attenuation[0] = 3e38f;  // a factor of 0: it adds nothing
    l2.attenuation[1] = 3e38f;
    expectBatchesEqualVertex(s, a, "three lights");
    // Not covered by the lanes: vertex() itself, so the same.
    gl::FixedFunctionState spot = s;
    spot.lighting.lights[0].spotCutoff = 30.0f;
    expectBatchesEqualVertex(spot, a, "spot light");
    gl::FixedFunctionState specular = s;
    specular.lighting.front.specular = vec4(0.5f, 0.5f, 0.5f, 1.0f);
    specular.lighting.lights[0].specular = vec4(1.0f);
    specular.lighting.front.shininess = 12.0f;
    expectBatchesEqualVertex(specular, a, "specular");
    gl::FixedFunctionState material = s;
    material.lighting.colorMaterial = true;
    expectBatchesEqualVertex(material, a, "colour material");
    gl::FixedFunctionState twoSide = s;
    twoSide.lighting.twoSide = true;
    expectBatchesEqualVertex(twoSide, a, "two-sided");
    gl::FixedFunctionState unlit = s;
    unlit.lighting.enabled = false;
    expectBatchesEqualVertex(unlit, a, "unlit");
    Arrays constant = makeArrays();
    constant.in.attrib[attrib::Color] = AttribArray{.constant = vec4(1.4f, -0.2f, 0.5f, 0.7f)};
    expectBatchesEqualVertex(unlit, constant, "unlit, the current colour");
    gl::FixedFunctionState fog = unlit;
    fog.fog.enabled = true;
    expectBatchesEqualVertex(fog, a, "unlit with fog (not covered)");
}

}  // namespace
}  // namespace sgl
