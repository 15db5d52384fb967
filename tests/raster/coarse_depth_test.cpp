// SPDX-License-Identifier: MIT
// Coarse depth rejection (raster/pipeline.cpp): from its second batch on, a draw skips a
// triangle in a tile when the triangle lies behind every depth the tile held at the end of its
// last visit. That must never change a pixel: one draw of many batches gives the colour, depth
// and fragment count of the same triangles drawn as single-batch draws (where nothing is
// skipped), for each depth format, LESS and LEQUAL, polygon offset and no depth writes.
#include <gtest/gtest.h>

#include <random>

#include "raster/pipeline.h"
#include "reference_raster.h"
#include "shader/builtin_programs.h"

namespace sgl {
namespace {

constexpr int W = 256, H = 192;  // 4 x 3 tiles

struct Scene {
    DepthFormat format = DepthFormat::D24S8;
    CompareFunc func = CompareFunc::Less;
    bool offset = false, depthWrite = true;
};

struct Result {
    std::vector<uint8_t> color;
    std::vector<uint32_t> depth;
    uint64_t fragments = 0, hidden = 0;
};

// 3.5 batches of triangles (Renderer::BatchPrimitives each) of a few to a few dozen pixels
// over the whole target, at depths in [0.15, 0.95], each in its own flat colour; every 97th
// repeats an earlier triangle's depth plane exactly (ties for LEQUAL). `split`: drawn as draws
// of one batch at most.
Result render(const Scene& sc, bool split) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, sc.format).value());
    fb.clearColor(vec4(0, 0, 0, 1));
    fb.clearDepth(1.0);
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.depthFunc = sc.func;
    st.depthWrite = sc.depthWrite;
    if (sc.offset) st.polygonOffset = {.factor = 1.0f, .units = 3.0f, .fill = true};
    std::mt19937 rng(77);
    std::uniform_real_distribution<float> u(-1.05f, 1.05f), d(-0.12f, 0.12f), z(0.15f, 0.95f),
        c(0.0f, 1.0f);
    std::vector<vec4> pos, col;
    constexpr int N = int(7 * Renderer::BatchPrimitives / 2);
    for (int i = 0; i < N; ++i) {
        const float cx = u(rng), cy = u(rng);
        const float zw = i % 97 == 96 ? (pos[size_t(3 * (i / 2))].z + 1.0f) * 0.5f : z(rng);
        const vec4 colour(c(rng), c(rng), c(rng), 1.0f);
        for (int k = 0; k < 3; ++k) {
            // Window depth zw at every vertex, or a slope of up to +-0.05 across the triangle.
            const float zk = i % 3 == 0 ? zw : std::clamp(zw + d(rng) * 0.4f, 0.0f, 1.0f);
            pos.push_back(vec4(cx + d(rng), cy + d(rng), 2.0f * zk - 1.0f, 1.0f));
            col.push_back(colour);
        }
    }
    VertexColorProgram prog;
    prog.xf = Transforms::from(mat4(1.0f), mat4(1.0f));
    prog.flat = true;
    VertexAttribs attribs = harness::makeAttribs(pos);
    attribs.attrib[attrib::Color] = {col.data(), AttribType::Float, 4};
    Renderer r;
    Result out;
    const uint32_t per = split ? uint32_t(Renderer::BatchPrimitives) : uint32_t(N);
    for (uint32_t first = 0; first < uint32_t(N); first += per) {
        DrawCall dc;
        dc.first = 3 * first;
        dc.count = 3 * std::min(per, uint32_t(N) - first);
        const auto s = r.draw(fb, st, prog, attribs, dc);
        EXPECT_TRUE(s.ok());
        if (!s.ok()) return out;
        out.fragments += s->fragments;
        out.hidden += s->hiddenInTile;
    }
    harness::readPixels(fb, out.color, out.depth);
    return out;
}

TEST(CoarseDepth, SkippingHiddenTrianglesChangesNoPixel) {
    std::vector<Scene> scenes;
    for (DepthFormat f : {DepthFormat::D16, DepthFormat::D24S8, DepthFormat::D32F})
        for (CompareFunc c : {CompareFunc::Less, CompareFunc::LessEqual}) scenes.push_back({f, c});
    scenes.push_back({.offset = true});
    scenes.push_back({.func = CompareFunc::LessEqual, .depthWrite = false});
    for (const Scene& sc : scenes) {
        SCOPED_TRACE(::testing::Message()
                     << "format " << int(sc.format) << " func " << int(sc.func) << " offset "
                     << sc.offset << " depth write " << sc.depthWrite);
        const Result whole = render(sc, false), parts = render(sc, true);
        EXPECT_EQ(parts.hidden, 0u) << "single-batch draws skip nothing";
        if (sc.depthWrite) {
            EXPECT_GT(whole.hidden, 1000u) << "the test must exercise the skip";
        }
        EXPECT_EQ(whole.fragments, parts.fragments);
        EXPECT_TRUE(whole.color == parts.color);
        EXPECT_TRUE(whole.depth == parts.depth);
        EXPECT_GT(whole.fragments, uint64_t(W * H)) << "overdraw";
    }
}

// A tile's depth bound lives for one draw: after a draw of several batches leaves near bounds
// everywhere and the depth buffer is cleared, the next draw through the same Renderer, of one
// batch or of several, must not skip what lies behind those stale bounds.
TEST(CoarseDepth, BoundsDoNotOutliveTheirDraw) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D24S8).value());
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.depthFunc = CompareFunc::Less;
    // `n` copies of two triangles covering the whole target, copy i at NDC depth z + i * dz.
    auto quads = [](int n, float z, float dz) {
        std::vector<vec4> pos;
        for (int i = 0; i < n; ++i)
            for (vec2 p :
                 {vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1)})
                pos.push_back(vec4(p.x, p.y, z + float(i) * dz, 1.0f));
        return pos;
    };
    ConstantColorProgram prog;
    prog.xf = Transforms::from(mat4(1.0f), mat4(1.0f));
    Renderer r;
    auto draw = [&](const std::vector<vec4>& pos) {
        VertexAttribs attribs = harness::makeAttribs(pos);
        DrawCall dc;
        dc.count = uint32_t(pos.size());
        return r.draw(fb, st, prog, attribs, dc).value();
    };
    // Two batches of triangles, each copy behind the one before.
    const int copies = int(Renderer::BatchPrimitives / 2) + 1000;
    const std::vector<vec4> nearMany = quads(copies, -0.9f, 1e-5f);
    fb.clearDepth(1.0);
    const DrawStats first = draw(nearMany);
    EXPECT_GT(first.hiddenInTile, 0u) << "the first draw must leave bounds";
    for (int far : {1, copies}) {
        fb.clearDepth(1.0);
        const DrawStats s = draw(quads(far, 0.8f, 0.0f));
        EXPECT_EQ(s.fragments, uint64_t(W * H)) << far << " far copies: the first one is drawn";
    }
}

// Functions other than LESS and LEQUAL, and programs that write gl_FragDepth, are never
// skipped.
TEST(CoarseDepth, OnlyLessAndLessEqualSkip) {
    for (CompareFunc c : {CompareFunc::Greater, CompareFunc::Always, CompareFunc::NotEqual}) {
        const Result whole = render({.func = c}, false);
        EXPECT_EQ(whole.hidden, 0u) << int(c);
    }
}

}  // namespace
}  // namespace sgl
