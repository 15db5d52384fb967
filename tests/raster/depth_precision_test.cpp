// SPDX-License-Identifier: MIT
// Depth precision, the lecture's coplanar scene: a red ground quad and a grid of thin green
// quads a little above it, seen at 50..130 units. Wherever the green grid covers a pixel it is
// nearer, so every red pixel left under it is z-fighting. The count depends on the depth
// format and on the near/far ratio (0.0001/1000 against 50/100), and reversed-Z with a float
// buffer removes it. Polygon offset removes the fighting of lines drawn over faces.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <random>

#include "math/transform.h"
#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

// depthToKey and floatToUnorm8 round with an addition of 2^52 (2^23) rather than a library
// call: the same as std::nearbyint (ties to even) on every value near and at the halfway
// points between keys, and on random values.
TEST(Rounding, KeysAndUnorm8AreNearbyint) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (DepthFormat f : {DepthFormat::D16, DepthFormat::D24S8}) {
        const double m = f == DepthFormat::D16 ? 65535.0 : 16777215.0;
        auto check = [&](double z) {
            ASSERT_EQ(depthToKey(f, z), uint32_t(std::nearbyint(z * m))) << z;
        };
        for (uint32_t k = 0; k < 70000; ++k) {
            const double tie = (double(k % uint32_t(m)) + 0.5) / m;
            check(tie);
            check(std::nextafter(tie, 0.0));
            check(std::nextafter(tie, 1.0));
            check(u(rng));
        }
    }
    for (int k = 0; k < 255; ++k) {
        const float tie = (float(k) + 0.5f) / 255.0f;
        for (float c :
             {tie, std::nextafter(tie, 0.0f), std::nextafter(tie, 1.0f), float(k) / 255.0f}) {
            if (c > 0.0f && c < 1.0f) {
                ASSERT_EQ(floatToUnorm8(c), uint8_t(std::nearbyint(c * 255.0f))) << c;
            }
        }
    }
    for (uint32_t bits = 0x3b000000u; bits < 0x3f800000u; bits += 97) {  // ~2^-9 .. 1
        const float c = std::bit_cast<float>(bits);
        ASSERT_EQ(floatToUnorm8(c), uint8_t(std::nearbyint(c * 255.0f))) << c;
    }
}

using harness::ClipSpaceProgram;

constexpr int W = 256, H = 192;

struct Projection {
    const char* name;
    float zNear, zFar;
    bool reversedZ = false;
};

const Projection Bad{"near 0.0001 far 1000", 0.0001f, 1000.0f};
const Projection Good{"near 50 far 100", 50.0f, 100.0f};
const Projection Medium{"near 1 far 1000", 1.0f, 1000.0f};
// Reversed-Z needs no far plane; 0.0001 keeps the bad near distance.
const Projection Reversed{"reversed-Z near 0.0001", 0.0001f, 0.0f, true};

mat4 clipFromWorld(const Projection& p) {
    const float fovy = radians(50.0f), aspect = float(W) / H;
    const mat4 clipFromEye = p.reversedZ ? perspectiveReversedZRadians(fovy, aspect, p.zNear)
                                         : perspectiveRadians(fovy, aspect, p.zNear, p.zFar);
    // From 30 units up, looking down at the middle of the ground: it is 50 to 130 away.
    return clipFromEye * lookAt(vec3(0, 30, 0), vec3(0, 0, -75), vec3(0, 1, 0));
}

PipelineState stateFor(const Framebuffer& fb, const Projection& p) {
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.depthFunc = p.reversedZ ? CompareFunc::Greater : CompareFunc::Less;
    st.clipDepth = p.reversedZ ? ClipDepth::ZeroToOne : ClipDepth::NegativeOneToOne;
    return st;
}

/// Appends quad [x0, x1] x [z0, z1] at height y (world space) as two triangles.
void addQuad(std::vector<vec4>& out, const mat4& m, float x0, float x1, float z0, float z1, float y) {
    const vec4 a = m * vec4(x0, y, z0, 1), b = m * vec4(x1, y, z0, 1), c = m * vec4(x1, y, z1, 1),
               d = m * vec4(x0, y, z1, 1);
    for (const vec4& v : {a, b, c, a, c, d}) out.push_back(v);
}

/// The green grid: strips 0.8 units wide every 4 units, both directions, at height y.
std::vector<vec4> gridQuads(const mat4& m, float y) {
    std::vector<vec4> out;
    for (float x = -60; x <= 60; x += 4) addQuad(out, m, x, x + 0.8f, -40, -110, y);
    for (float z = -40; z >= -110; z -= 4) addQuad(out, m, -60, 60, z, z - 0.8f, y);
    return out;
}

Result<DrawStats> drawTriangles(Renderer& r, Framebuffer& fb, const PipelineState& st,
                                const std::vector<vec4>& pos, vec4 color) {
    ClipSpaceProgram prog;
    prog.color = color;
    DrawCall dc;
    dc.count = uint32_t(pos.size());
    return r.draw(fb, st, prog, harness::makeAttribs(pos), dc);
}

struct Fighting {
    int red = 0;    ///< pixels under the grid that are not green
    int cover = 0;  ///< pixels the grid covers
};

/// Draws ground then grid (grid `lift` units above) and counts z-fighting pixels.
Fighting zFighting(DepthFormat format, const Projection& p, float lift, const char* dump = nullptr) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, format).value());
    Framebuffer alone = std::move(Framebuffer::create(W, H, format).value());
    const mat4 m = clipFromWorld(p);
    const PipelineState st = stateFor(fb, p);
    const double clearZ = p.reversedZ ? 0.0 : 1.0;
    Renderer r;
    PipelineState noDepth = st;
    noDepth.depthTest = false;
    std::vector<vec4> ground;
    addQuad(ground, m, -60, 60, -40, -110, 0.0f);
    const std::vector<vec4> grid = gridQuads(m, lift);

    fb.clearColor(vec4(0, 0, 0, 1));
    fb.clearDepth(clearZ);
    EXPECT_TRUE(drawTriangles(r, fb, st, ground, vec4(1, 0, 0, 1)).ok());
    EXPECT_TRUE(drawTriangles(r, fb, st, grid, vec4(0, 1, 0, 1)).ok());
    // Where the grid lands, regardless of depth.
    alone.clearColor(vec4(0, 0, 0, 1));
    EXPECT_TRUE(drawTriangles(r, alone, noDepth, grid, vec4(0, 1, 0, 1)).ok());
    if (dump) harness::dumpImage(dump, fb);

    // Every grid pixel that does not end up green is wrong: red where the ground won the tie,
    // black where neither could pass against the cleared depth (a D16 buffer with the near
    // plane at 0.0001 stores everything past ~13 units as 1.0, the clear value).
    Fighting f;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            if (alone.color(x, y)[1] != 255) continue;
            ++f.cover;
            f.red += fb.color(x, y)[1] != 255 ? 1 : 0;
        }
    return f;
}

TEST(DepthPrecision, CoplanarGridFightsMoreWithFewerBitsAndWorseNearPlane) {
    // The grid is 0.02 units above the ground, seen from 50..130 units at about 22 degrees:
    // along a view ray it is ~0.05 units nearer. In window depth that is
    //   near 50 / far 100:  ~1e-4     (every format resolves it)
    //   near 1 / far 1000:  ~1e-5     (below D16's step of 1.5e-5, above D24's 6e-8)
    //   near 0.0001:        ~1e-12    (below every format's step near z = 1, float included)
    // Much smaller lifts are not a test of the depth buffer: float clip coordinates and the
    // 1/256-pixel snapping (which tilts each triangle's depth plane by |grad z| * 0.003 px)
    // then decide, for every format alike.
    const float lift = 0.02f;
    const DepthFormat formats[3] = {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F};
    Fighting f[3][3];  // [projection: good, medium, bad][format]
    const Projection* projections[3] = {&Good, &Medium, &Bad};
    std::printf("pixels under the grid that are not green (z-fighting), lift %.2f:\n", lift);
    for (int p = 0; p < 3; ++p) {
        for (int k = 0; k < 3; ++k) {
            const std::string dump = std::string("zfight_") + char('0' + p) + "_" + std::to_string(depthBits(formats[k]));
            f[p][k] = zFighting(formats[k], *projections[p], lift, dump.c_str());
        }
        std::printf("  %-22s D16 %5d  D24 %5d  D32F %5d  of %d\n", projections[p]->name, f[p][0].red,
                    f[p][1].red, f[p][2].red, f[p][0].cover);
    }
    const Fighting rev = zFighting(DepthFormat::D32F, Reversed, lift, "zfight_reversed_32");
    std::printf("  %-22s D32F %5d of %d\n", Reversed.name, rev.red, rev.cover);

    for (int p = 0; p < 3; ++p) {
        ASSERT_GT(f[p][0].cover, 5000) << projections[p]->name;
        // Fewer bits, more fighting: D16 > D24 >= D32F wherever the format matters at all.
        if (p > 0) {
            EXPECT_GT(f[p][0].red, f[p][1].red) << projections[p]->name;
        }
        EXPECT_GE(f[p][0].red, f[p][1].red) << projections[p]->name;
        EXPECT_GE(f[p][1].red, f[p][2].red) << projections[p]->name;
    }
    for (int k = 0; k < 3; ++k) {
        // A worse near/far ratio, more fighting, for every format.
        EXPECT_LE(f[0][k].red, f[1][k].red) << depthBits(formats[k]);
        EXPECT_LT(f[1][k].red, f[2][k].red) << depthBits(formats[k]);
        EXPECT_LT(f[0][k].red, f[0][k].cover / 100) << "near 50 / far 100 resolves the lift";
        EXPECT_GT(f[2][k].red, f[2][k].cover / 2) << "near 0.0001 wastes every format";
    }
    EXPECT_GT(f[1][0].red, f[1][0].cover / 10) << "D16 cannot resolve 1e-5";
    EXPECT_LT(f[1][1].red, f[1][1].cover / 100) << "D24 can";
    // Reversed-Z in float: the exponent spreads the precision over the whole range.
    EXPECT_LT(rev.red, rev.cover / 100);
}

// ---------------------------------------------------------------------------------------------
// Polygon offset.

struct LineOutcome {
    uint64_t passed = 0;  ///< line fragments that passed the depth test over the face
    uint64_t alone = 0;   ///< line fragments drawn over nothing
};

LineOutcome linesOverFace(DepthFormat format, const Projection& p, bool offsetFace, bool wireframe,
                          bool offsetLines, const char* dump = nullptr) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, format).value());
    const mat4 m = clipFromWorld(p);
    PipelineState st = stateFor(fb, p);
    Renderer r;
    // The ground as a 6 x 6 grid of cells, two triangles each.
    std::vector<vec4> ground;
    for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i)
            addQuad(ground, m, -60 + 20.0f * i, -40 + 20.0f * i, -40 - 11.0f * j, -51 - 11.0f * j, 0.0f);
    // Lines in the same plane: a grid of GL_LINES, or the ground's own edges (polygon mode).
    std::vector<vec4> lines;
    for (float x = -58; x <= 58; x += 7) {
        lines.push_back(m * vec4(x, 0, -41, 1));
        lines.push_back(m * vec4(x + 3, 0, -108, 1));
    }
    for (float z = -42; z >= -108; z -= 5) {
        lines.push_back(m * vec4(-59, 0, z, 1));
        lines.push_back(m * vec4(59, 0, z - 2, 1));
    }
    auto drawLines = [&](Framebuffer& target, PipelineState s) {
        ClipSpaceProgram prog;
        prog.color = vec4(1, 1, 1, 1);
        DrawCall dc;
        if (wireframe) {
            s.polygonModeFront = s.polygonModeBack = PolygonMode::Line;
            if (offsetLines) {
                // Pull the edges towards the eye: negative factor and units.
                s.polygonOffset = {-1.0f, -1.0f, false, true, false};
            }
            dc.count = uint32_t(ground.size());
            return r.draw(target, s, prog, harness::makeAttribs(ground), dc);
        }
        dc.topology = Topology::Lines;
        dc.count = uint32_t(lines.size());
        return r.draw(target, s, prog, harness::makeAttribs(lines), dc);
    };
    const double clearZ = p.reversedZ ? 0.0 : 1.0;

    LineOutcome out;
    fb.clearColor(vec4(0, 0, 0, 1));
    fb.clearDepth(clearZ);
    Result<DrawStats> a = drawLines(fb, st);
    EXPECT_TRUE(a.ok());
    out.alone = a.ok() ? a->fragments : 0;

    fb.clearColor(vec4(0, 0, 0, 1));
    fb.clearDepth(clearZ);
    PipelineState face = st;
    // Push the face away from the eye: factor 1 (its depth slope) and 1 unit of the format.
    if (offsetFace) face.polygonOffset = {1.0f, 1.0f, true, false, false};
    EXPECT_TRUE(drawTriangles(r, fb, face, ground, vec4(0.3f, 0.3f, 0.8f, 1)).ok());
    Result<DrawStats> b = drawLines(fb, st);
    EXPECT_TRUE(b.ok());
    out.passed = b.ok() ? b->fragments : 0;
    if (dump) harness::dumpImage(dump, fb);
    return out;
}

// A primitive of constant window depth gets that depth at every pixel, even at a rounding
// tie: z = 0.5 is 8388607.5 steps at 24 bits, and a depth summed as w0 z0 + w1 z1 + w2 z2
// with weights that miss 1 by an ulp would round some pixels down and others up (found by the
// GL differential suite: GL_EQUAL against another z = 0.5 primitive then fails at random).
TEST(DepthPrecision, ConstantDepthIsExactAtEveryPixel) {
    constexpr int N = 64;
    const Viewport vp{0, 0, N, N};
    Renderer r;
    ClipSpaceProgram prog;
    for (DepthFormat f : {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F}) {
        Framebuffer fb = std::move(Framebuffer::create(N, N, f).value());
        PipelineState st = harness::fullViewport(fb);
        st.depthTest = true;
        st.depthFunc = CompareFunc::Always;
        for (double z : {0.5, 0.25, 1.0 / 3.0}) {
            std::vector<vec4> pos;
            // Irregular triangles so that the barycentric weights are not simple fractions.
            for (const auto& [x, y] : {std::pair{0.3, 1.7}, {63.1, 5.9}, {21.4, 62.2}, {63.1, 5.9},
                                       {60.8, 63.3}, {21.4, 62.2}})
                pos.push_back(harness::ndcFromWindow(vp, x, y, z));
            fb.clearDepth(1.0);
            DrawCall dc;
            dc.count = 6;
            ASSERT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok());
            // The key of the depth the vertices carry (ndcFromWindow's float rounding included).
            const uint32_t key = fb.depthKey(32, 32);
            int drawn = 0;
            for (int y = 0; y < N; ++y)
                for (int x = 0; x < N; ++x) {
                    const uint32_t k = fb.depthKey(x, y);
                    if (k == depthToKey(f, 1.0)) continue;  // not covered
                    ++drawn;
                    ASSERT_EQ(k, key) << "bits " << depthBits(f) << " z " << z << " at " << x << ","
                                      << y;
                }
            EXPECT_GT(drawn, 2500);
            // Fixed point: the nearest step (a float z off by an ulp cannot move it, except at
            // the tie itself, which depthKeyMatches allows either way). D32F stores the float
            // the viewport transform gives, an ulp or two from z.
            if (f != DepthFormat::D32F) {
                EXPECT_TRUE(ref::depthKeyMatches(f, key, z)) << "bits " << depthBits(f) << " z " << z;
            }
        }
    }
}

TEST(DepthPrecision, PolygonOffsetIsFactorTimesSlopePlusUnitsSteps) {
    // GL 4.6 §14.6.5: o = factor * max(|dz/dx|, |dz/dy|) + units * r, with r one step of a
    // fixed-point format and 2^(e - 23) for float (e the exponent of the largest z).
    constexpr int N = 64;
    const Viewport vp{0, 0, N, N};
    Renderer r;
    ClipSpaceProgram prog;
    for (DepthFormat f : {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F}) {
        Framebuffer fb = std::move(Framebuffer::create(N, N, f).value());
        PipelineState st = harness::fullViewport(fb);
        st.depthTest = true;
        st.depthFunc = CompareFunc::Always;
        for (const auto& [factor, units] : {std::pair{0.0f, 1.0f}, {0.0f, 3.0f}, {0.0f, -2.0f},
                                            {1.0f, 0.0f}, {2.0f, 1.0f}, {-1.0f, 0.0f}}) {
            st.polygonOffset = {factor, units, true, false, false};
            // Window depth 0.5 + (x - 32) / 256 (0.375 .. 0.625): dz/dx = 1/256, dz/dy = 0.
            std::vector<vec4> pos;
            for (const auto& [x, y] : {std::pair{0.0, 0.0}, {64.0, 0.0}, {64.0, 64.0}, {0.0, 0.0}, {64.0, 64.0}, {0.0, 64.0}})
                pos.push_back(harness::ndcFromWindow(vp, x, y, 0.5 + (x - 32) / 256));
            fb.clearDepth(1.0);
            DrawCall dc;
            dc.count = 6;
            ASSERT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok());
            // r: D32F's largest vertex z is 0.625, exponent -1, so 2^-24.
            const double step = f == DepthFormat::D16 ? 1.0 / 65535 : f == DepthFormat::D24S8 ? 1.0 / 16777215
                                                                                           : std::ldexp(1.0, -24);
            for (int x : {3, 31, 60}) {
                const double z = 0.5 + (x + 0.5 - 32) / 256 + factor / 256.0 + units * step;
                EXPECT_TRUE(ref::depthKeyMatches(f, fb.depthKey(x, 17), z))
                    << "bits " << depthBits(f) << " factor " << factor << " units " << units << " x " << x
                    << ": key " << fb.depthKey(x, 17) << ", expected " << depthToKey(f, z);
            }
        }
    }
}

TEST(DepthPrecision, PolygonOffsetOnTheFaceRemovesLineFighting) {
    for (DepthFormat f : {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F}) {
        const LineOutcome without = linesOverFace(f, Good, false, false, false,
                                                  f == DepthFormat::D24S8 ? "offset_lines_without" : nullptr);
        const LineOutcome with = linesOverFace(f, Good, true, false, false,
                                               f == DepthFormat::D24S8 ? "offset_lines_with" : nullptr);
        std::printf("lines over a face, depth bits %d: %llu/%llu pass without offset, %llu/%llu with\n",
                    depthBits(f), (unsigned long long)without.passed, (unsigned long long)without.alone,
                    (unsigned long long)with.passed, (unsigned long long)with.alone);
        ASSERT_GT(with.alone, 1000u);
        EXPECT_LT(without.passed, without.alone * 9 / 10) << "coplanar lines should fight, bits " << depthBits(f);
        EXPECT_EQ(with.passed, with.alone) << "bits " << depthBits(f);
    }
}

TEST(DepthPrecision, PolygonOffsetLineRemovesWireframeFighting) {
    for (DepthFormat f : {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F}) {
        const LineOutcome without = linesOverFace(f, Good, false, true, false);
        const LineOutcome with = linesOverFace(f, Good, false, true, true,
                                               f == DepthFormat::D24S8 ? "offset_wireframe" : nullptr);
        std::printf("wireframe over its faces, depth bits %d: %llu/%llu pass without, %llu/%llu with\n",
                    depthBits(f), (unsigned long long)without.passed, (unsigned long long)without.alone,
                    (unsigned long long)with.passed, (unsigned long long)with.alone);
        ASSERT_GT(with.alone, 1000u);
        EXPECT_LT(without.passed, without.alone * 9 / 10) << "bits " << depthBits(f);
        EXPECT_EQ(with.passed, with.alone) << "bits " << depthBits(f);
    }
}

}  // namespace
}  // namespace sgl
