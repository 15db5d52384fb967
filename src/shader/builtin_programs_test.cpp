// SPDX-License-Identifier: MIT
// The built-in vertex stages' batches (Program::vertices, SIMD lanes) against vertex() one
// vertex at a time, bit for bit, in every build and batch size. BlinnPhongProgram's fragment
// stage, in every SIMD build and batch size, against the formula
// evaluated one fragment at a time in float, with the same operations in the same order. The
// specular lobe is the one place they may differ: for a whole shininess the shader raises to the
// power exactly (binary powering in double, rounded once), so the reference uses the correctly
// rounded double pow; otherwise both use std::pow(float, float).
#include "shader/builtin_programs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "math/transform.h"
#include "util/simd_target.h"

namespace sgl {
namespace {

struct Lane {
    float p[3], n[3];
};

float dot3(const float* a, const float* b) {
    return 0.0f + a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void safeNormalize(const float* v, float* out) {
    const float l = std::sqrt(dot3(v, v));
    if (l > 0.0f) {
        for (int k = 0; k < 3; ++k) out[k] = v[k] / l;
    } else {
        out[0] = out[1] = 0.0f;
        out[2] = 1.0f;
    }
}

vec3 reference(const BlinnPhongProgram& prog, const Lane& f, bool exactLobe) {
    float n[3], d[3], l[3], v[3], h[3], lv[3], mp[3];
    safeNormalize(f.n, n);
    const float lp[3] = {prog.light.positionEye.x, prog.light.positionEye.y,
                         prog.light.positionEye.z};
    for (int k = 0; k < 3; ++k) d[k] = lp[k] - f.p[k];
    const float r2 = std::max(dot3(d, d), 1e-12f);
    const float r = std::sqrt(r2);
    for (int k = 0; k < 3; ++k) l[k] = d[k] / r;
    const float nl = dot3(n, l);
    const float diffuse = prog.light.intensity * std::max(0.0f, nl) / r2;
    for (int k = 0; k < 3; ++k) mp[k] = 0.0f - f.p[k];
    safeNormalize(mp, v);
    for (int k = 0; k < 3; ++k) lv[k] = l[k] + v[k];
    safeNormalize(lv, h);
    const float nh = std::max(0.0f, dot3(n, h));
    const float lobe = exactLobe ? float(std::pow(double(nh), double(prog.shininess)))
                                 : std::pow(nh, prog.shininess);
    const float spec = nl > 0.0f ? prog.light.intensity * lobe / r2 : 0.0f;
    return {prog.ka.x + prog.kd.x * diffuse + prog.ks.x * spec,
            prog.ka.y + prog.kd.y * diffuse + prog.ks.y * spec,
            prog.ka.z + prog.kd.z * diffuse + prog.ks.z * spec};
}

// Random quads of eye positions in front of the eye and normals facing about anywhere, many
// with the light near the mirror direction so that N.H is close to 1 and the lobe matters; a
// few lanes with a zero normal or at the eye (safeNormalize's fallback). The quads are shaded
// `batch` at a time through fragmentQuads (1: fragment()) with the build `target`.
int countMismatches(float shininess, bool exactLobe, int quads, int* lobeLit, SimdTarget target,
                    int batch) {
    EXPECT_TRUE(setSimdTarget(target));
    BlinnPhongProgram prog;
    prog.shininess = shininess;
    prog.light.positionEye = vec3(1.5f, 2.0f, 0.5f);
    prog.light.intensity = 11.0f;
    prog.ks = vec3(0.5f, 0.45f, 0.4f);
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<FragmentQuad> all(static_cast<size_t>(quads));
    std::vector<std::array<Lane, 4>> lanes(static_cast<size_t>(quads));
    for (int q = 0; q < quads; ++q) {
        FragmentQuad& quad = all[size_t(q)];
        for (int i = 0; i < 4; ++i) {
            Lane& f = lanes[size_t(q)][size_t(i)];
            f.p[0] = u(rng);
            f.p[1] = u(rng);
            f.p[2] = -3.0f + u(rng);
            // Half the lanes get a normal close to the halfway vector (a bright highlight).
            float h[3] = {prog.light.positionEye.x - f.p[0], prog.light.positionEye.y - f.p[1],
                          prog.light.positionEye.z - f.p[2]};
            const float hl = std::sqrt(dot3(h, h)), pl = std::sqrt(dot3(f.p, f.p));
            for (int k = 0; k < 3; ++k) h[k] = h[k] / hl - f.p[k] / pl;
            const bool highlight = (q + i) % 2 == 0;
            for (int k = 0; k < 3; ++k) f.n[k] = highlight ? h[k] + 0.05f * u(rng) : u(rng);
            if (q % 37 == 5 && i == 1)
                for (float& c : f.n) c = 0.0f;
            if (q % 41 == 7 && i == 2)
                for (float& c : f.p) c = 0.0f;
            for (int k = 0; k < 3; ++k) {
                quad.varyings[k][i] = f.p[k];
                quad.varyings[3 + k][i] = f.n[k];
            }
        }
        quad.mask = 0xf;
    }
    const std::vector<FragmentQuad> unshaded = all;
    for (int q = 0; q < quads; q += batch) {
        const int n = std::min(batch, quads - q);
        if (batch == 1)
            prog.fragment(all[size_t(q)]);
        else
            prog.fragmentQuads(&all[size_t(q)], n);
    }
    // The same batches through fragmentQuadsRgba8: floatToUnorm8 of each colour, as bytes.
    const auto unorm8 = [](float c) -> uint32_t {
        if (!(c > 0.0f)) return 0;
        if (c >= 1.0f) return 255;
        return uint32_t(std::nearbyint(c * 255.0f));
    };
    std::vector<FragmentQuad> bytesShaded = unshaded;
    std::vector<std::array<uint32_t, 4>> rgba(static_cast<size_t>(quads));
    for (int q = 0; q < quads; q += batch) {
        const int n = std::min(batch, quads - q);
        EXPECT_TRUE(prog.fragmentQuadsRgba8(&bytesShaded[size_t(q)], n,
                                            reinterpret_cast<uint32_t(*)[4]>(&rgba[size_t(q)])));
    }
    int byteMismatches = 0;
    for (int q = 0; q < quads; ++q)
        for (int i = 0; i < 4; ++i) {
            const vec4 c = all[size_t(q)].gl_FragColor[i];
            const uint32_t want =
                unorm8(c.x) | unorm8(c.y) << 8 | unorm8(c.z) << 16 | unorm8(c.w) << 24;
            if (rgba[size_t(q)][size_t(i)] != want || bytesShaded[size_t(q)].mask != 0xf)
                ++byteMismatches;
        }
    EXPECT_EQ(byteMismatches, 0) << "fragmentQuadsRgba8, " << simdTargetName(target) << ", batch "
                                 << batch;
    int mismatches = 0;
    *lobeLit = 0;
    for (int q = 0; q < quads; ++q)
        for (int i = 0; i < 4; ++i) {
            const vec3 want = reference(prog, lanes[size_t(q)][size_t(i)], exactLobe);
            const vec4 got = all[size_t(q)].gl_FragColor[i];
            if (std::memcmp(&got, &want, sizeof want) != 0 || got.w != 1.0f) ++mismatches;
            if (got.x > 0.9f) ++*lobeLit;
        }
    return mismatches;
}

// Every build this CPU runs, each with every batch size: the same colours as the one-fragment
// formula (so the same as each other).
class BlinnPhong : public ::testing::Test {
  protected:
    void TearDown() override { setSimdTarget(saved_); }
    template <class F>
    void forEachBuild(F f) {
        for (SimdTarget t :
             {SimdTarget::Scalar, SimdTarget::Vector, SimdTarget::Avx2, SimdTarget::Avx512}) {
            if (!simdTargetSupported(t)) {
                std::printf("note: no %s build on this CPU\n", simdTargetName(t));
                continue;
            }
            for (int batch = 1; batch <= MaxQuadBatch; ++batch) f(t, batch);
        }
    }
    SimdTarget saved_ = simdTarget();
};

TEST_F(BlinnPhong, WholeShininessGivesTheCorrectlyRoundedPower) {
    forEachBuild([](SimdTarget t, int batch) {
        for (float s : {1.0f, 2.0f, 32.0f, 60.0f, 100.0f, 1000.0f}) {
            int lit = 0;
            EXPECT_EQ(countMismatches(s, /*exactLobe=*/true, 4003, &lit, t, batch), 0)
                << "shininess " << s << ", " << simdTargetName(t) << ", batch " << batch;
            EXPECT_GT(lit, 100) << "shininess " << s << ": the highlight was too rarely bright";
        }
    });
}

TEST_F(BlinnPhong, OtherShininessUsesPowf) {
    forEachBuild([](SimdTarget t, int batch) {
        for (float s : {0.5f, 32.5f, 1500.0f}) {
            int lit = 0;
            EXPECT_EQ(countMismatches(s, /*exactLobe=*/false, 4003, &lit, t, batch), 0)
                << "shininess " << s << ", " << simdTargetName(t) << ", batch " << batch;
        }
    });
}

TEST_F(BlinnPhong, ZeroShininessIsOneAsPow) {
    // pow(x, 0) is 1 even for x == 0 (a normal facing away from H), so the lobe is ks * I / r^2
    // wherever N.L > 0.
    forEachBuild([](SimdTarget t, int batch) {
        int lit = 0;
        EXPECT_EQ(countMismatches(0.0f, /*exactLobe=*/true, 1001, &lit, t, batch), 0)
            << simdTargetName(t) << ", batch " << batch;
    });
}

// Random vertices through a perspective camera: positions as 3- and 4-component arrays (w
// from the array or 1), normals of every direction, some zero (safeNormalize's fallback), one
// vertex at the light (r^2 clamped); the indices in a scattered order, shaded `batch` at a
// time. Each output must equal vertex()'s for the same index, bit for bit.
void checkVertexBatches(const Program& prog, const VertexAttribs& in, SimdTarget target,
                        int batch) {
    ASSERT_TRUE(setSimdTarget(target));
    const int count = prog.layout().count;
    std::vector<uint32_t> order(in.vertexCount);
    for (uint32_t i = 0; i < in.vertexCount; ++i) order[i] = (i * 7919u) % in.vertexCount;
    int mismatches = 0;
    for (size_t first = 0; first < order.size(); first += size_t(batch)) {
        const int n = int(std::min(order.size() - first, size_t(batch)));
        VertexOut got[MaxVertexBatch], want[MaxVertexBatch];
        for (int k = 0; k < n; ++k) {
            for (VertexOut* o : {&got[k], &want[k]}) {
                o->gl_Position = vec4(-7.0f);
                for (float& v : o->varyings) v = 0.0f;
            }
        }
        prog.vertices(in, &order[first], n, got);
        for (int k = 0; k < n; ++k) prog.vertex(in, order[first + size_t(k)], want[k]);
        for (int k = 0; k < n; ++k) {
            const bool same =
                std::memcmp(&got[k].gl_Position, &want[k].gl_Position, sizeof(vec4)) == 0 &&
                std::memcmp(got[k].varyings, want[k].varyings, sizeof(float) * size_t(count)) == 0;
            if (!same && ++mismatches <= 3)
                ADD_FAILURE() << "vertex " << order[first + size_t(k)] << ": gl_Position "
                              << got[k].gl_Position << " want " << want[k].gl_Position;
        }
    }
    EXPECT_EQ(mismatches, 0) << simdTargetName(target) << ", batch " << batch;
}

TEST(BuiltinVertices, BatchesEqualVertexInEveryBuild) {
    const SimdTarget saved = simdTarget();
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    constexpr uint32_t Count = 997;
    std::vector<float> p2, p3, p4, nrm, interleaved;
    const vec3 lightEye(1.5f, 2.0f, 0.5f);
    const mat4 eyeFromObject = translate(vec3(0.1f, -0.2f, -4.0f)) *
                               rotateRadians(0.7f, vec3(0.3f, 1.0f, 0.2f)) *
                               scale(vec3(1.0f, 1.3f, 0.8f));
    for (uint32_t i = 0; i < Count; ++i) {
        vec4 p(u(rng), u(rng), u(rng), 1.0f + 0.25f * u(rng));
        vec3 n(u(rng), u(rng), u(rng));
        if (i % 53 == 3) n = vec3(0.0f);
        if (i == 11) {  // at the light: r^2 is 0 before the clamp
            const vec4 o = *inverse(eyeFromObject) * vec4(lightEye, 1.0f);
            p = vec4(o.x / o.w, o.y / o.w, o.z / o.w, 1.0f);
        }
        for (int c = 0; c < 3; ++c) p3.push_back(p[c]), nrm.push_back(n[c]);
        for (int c = 0; c < 4; ++c) p4.push_back(p[c]);
        for (int c = 0; c < 2; ++c) p2.push_back(p[c]);
        // Position (3), normal (3) and a padding float per vertex: a stride of 28 bytes.
        for (int c = 0; c < 3; ++c) interleaved.push_back(p[c]);
        for (int c = 0; c < 3; ++c) interleaved.push_back(n[c]);
        interleaved.push_back(-7.0f);
    }
    const Transforms xf =
        Transforms::from(perspectiveRadians(0.8f, 1.5f, 0.1f, 100.0f), eyeFromObject);
    ConstantColorProgram constant;
    constant.xf = xf;
    GouraudLambertProgram lambert;
    lambert.xf = xf;
    lambert.light = {lightEye, 11.0f};
    lambert.ka = vec3(0.15f, 0.1f, 0.05f);
    lambert.kd = vec3(0.8f, 0.7f, 0.6f);
    BlinnPhongProgram phong;
    phong.xf = xf;
    // 2, 3 and 4-component positions; then (5) one interleaved array with a stride, and (6) a
    // current normal with no array.
    for (int size : {2, 3, 4, 5, 6}) {
        VertexAttribs in;
        in.vertexCount = Count;
        const float* pos = size == 2 ? p2.data() : size == 4 ? p4.data() : p3.data();
        in.attrib[attrib::Position] = {pos, AttribType::Float, std::min(size, 4)};
        in.attrib[attrib::Normal] = {nrm.data(), AttribType::Float, 3};
        if (size == 5) {
            in.attrib[attrib::Position] = {interleaved.data(), AttribType::Float, 3, 28};
            in.attrib[attrib::Normal] = {interleaved.data() + 3, AttribType::Float, 3, 28};
        }
        if (size >= 5) in.attrib[attrib::Position].size = 3;
        if (size == 6) {
            in.attrib[attrib::Normal].data = nullptr;
            in.attrib[attrib::Normal].constant = vec4(0.2f, -0.6f, 0.7f, 0.0f);
        }
        for (SimdTarget t :
             {SimdTarget::Scalar, SimdTarget::Vector, SimdTarget::Avx2, SimdTarget::Avx512}) {
            if (!simdTargetSupported(t)) continue;
            for (int batch = 1; batch <= MaxVertexBatch; ++batch) {
                SCOPED_TRACE(testing::Message() << "position case " << size);
                checkVertexBatches(constant, in, t, batch);
                checkVertexBatches(lambert, in, t, batch);
                checkVertexBatches(phong, in, t, batch);
            }
        }
    }
    setSimdTarget(saved);
}

}  // namespace
}  // namespace sgl
