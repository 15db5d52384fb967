// SPDX-License-Identifier: MIT
// Fast clears (issue #5): a clear deferred on the framebuffer (Framebuffer::deferClearColor,
// deferClearDepth) and applied by the next draw, tile by tile, gives the colour and depth
// buffers of the same clear done at once, for every thread count; it stays deferred until a
// draw or resolveClears applies it; a draw applies the colour clear whatever it returns; and
// the depth clear of the tiles a draw does not rasterize stays deferred (depthKey gives it)
// until a later draw touches them or resolveClears.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <random>

#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

constexpr int W = 333, H = 257;  // not a multiple of the tile size

struct Buffers {
    std::vector<uint8_t> color;
    std::vector<uint32_t> depth;
    bool operator==(const Buffers&) const = default;
};

// The pixels as the framebuffer's readers see them: depth through depthKey, which gives a
// deferred depth clear's key where it is not yet applied.
Buffers read(const Framebuffer& fb) {
    Buffers b;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const uint8_t* p = fb.color(x, y);
            b.color.insert(b.color.end(), p, p + 4);
            b.depth.push_back(fb.depthKey(x, y));
        }
    return b;
}

// The depth keys in memory (depthKeys()), as written so far.
std::vector<uint32_t> storedDepth(const Framebuffer& fb) {
    return {fb.depthKeys(), fb.depthKeys() + size_t(fb.width()) * size_t(fb.height())};
}

// A framebuffer with distinct content in every pixel, so that a clear applied to the wrong
// pixels, or not at all, shows.
Framebuffer noisyBuffer() {
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D24S8).value());
    std::mt19937 rng(5);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            for (int k = 0; k < 4; ++k) fb.color(x, y)[k] = uint8_t(rng());
            fb.depthKeys()[size_t(y) * W + size_t(x)] = rng() & 0xffffffu;
        }
    return fb;
}

// How a scene clears: the same calls, given either Framebuffer::clear* (now) or defer*.
struct Clears {
    std::function<void(Framebuffer&, vec4, const Rect*, const bool*)> color;
    std::function<void(Framebuffer&, double, const Rect*)> depth;
};
const Clears Now{
    [](Framebuffer& fb, vec4 c, const Rect* s, const bool* m) { fb.clearColor(c, s, m); },
    [](Framebuffer& fb, double z, const Rect* s) { fb.clearDepth(z, s); }};
const Clears Deferred{
    [](Framebuffer& fb, vec4 c, const Rect* s, const bool* m) { fb.deferClearColor(c, s, m); },
    [](Framebuffer& fb, double z, const Rect* s) { fb.deferClearDepth(z, s); }};

// Depth-tested triangles over the whole buffer: `count` of them, so that more than one batch
// (Renderer::BatchPrimitives) runs when count is large; a scissor test when `scissor`, so that
// tiles outside it get no primitive at all.
void drawScene(Renderer& r, Framebuffer& fb, int count, bool scissor, unsigned seed) {
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.scissorTest = scissor;
    st.scissor = {70, 40, 150, 90};
    harness::ClipSpaceProgram prog;
    prog.varyingCount = 4;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.1f, 1.1f), c(0.0f, 1.0f), d(-0.3f, 0.3f);
    std::vector<vec4> pos, col;
    for (int i = 0; i < count; ++i) {
        const vec4 p(u(rng), u(rng), u(rng) * 0.9f, 1.0f);
        for (int k = 0; k < 3; ++k) {
            pos.push_back(vec4(p.x + d(rng), p.y + d(rng), p.z + 0.1f * d(rng), 1.0f));
            col.push_back(vec4(c(rng), c(rng), c(rng), 1.0f));
        }
    }
    DrawCall dc;
    dc.count = uint32_t(pos.size());
    ASSERT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(pos, &col), dc).ok());
}

// One scene: a sequence of clears (through `how`), then a draw. Returns the buffers.
using Scene = std::function<void(Renderer&, Framebuffer&, const Clears&)>;
Buffers run(const Scene& scene, const Clears& how, int threads) {
    ThreadPool pool(threads);
    Renderer r;
    r.setThreadPool(&pool);
    Framebuffer fb = noisyBuffer();
    scene(r, fb, how);
    EXPECT_FALSE(fb.colorClearPending());
    const Buffers seen = read(fb);
    // What is still deferred is depth, and applying it gives in memory what depthKey gave.
    r.resolveClears(fb);
    EXPECT_FALSE(fb.clearPending());
    EXPECT_EQ(storedDepth(fb), seen.depth);
    return seen;
}

TEST(FastClear, DeferredClearsGiveThePixelsOfClearsDoneAtOnce) {
    const Rect band{-20, 30, 200, 100};  // partly outside the buffer
    const Rect inner{100, 60, 40, 40};
    const bool redAlpha[4] = {true, false, false, true};
    const std::vector<std::pair<const char*, Scene>> scenes = {
        {"colour and depth, then a draw",
         [](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(0.2f, 0.4f, 0.6f, 1.0f), nullptr, nullptr);
             c.depth(fb, 1.0, nullptr);
             drawScene(r, fb, 500, false, 1);
         }},
        {"a scissored draw (tiles without primitives)",
         [](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(1.0f, 0.0f, 0.5f, 0.25f), nullptr, nullptr);
             c.depth(fb, 0.75, nullptr);
             drawScene(r, fb, 300, true, 2);
         }},
        {"a draw of several batches",
         [](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(0.0f, 1.0f, 0.0f, 1.0f), nullptr, nullptr);
             c.depth(fb, 1.0, nullptr);
             drawScene(r, fb, int(Renderer::BatchPrimitives) + 2000, false, 3);
         }},
        {"scissored and masked clears",
         [&](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(0.9f, 0.8f, 0.7f, 0.6f), &band, redAlpha);
             c.depth(fb, 0.25, &band);
             drawScene(r, fb, 400, false, 4);
         }},
        {"colour only, then depth only",
         [](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(0.5f), nullptr, nullptr);
             drawScene(r, fb, 200, false, 5);
             c.depth(fb, 1.0, nullptr);
             drawScene(r, fb, 200, false, 6);
         }},
        {"a clear that covers an earlier one replaces it",
         [](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(1.0f, 0.0f, 0.0f, 1.0f), nullptr, nullptr);
             c.depth(fb, 0.5, nullptr);
             c.color(fb, vec4(0.0f, 0.0f, 1.0f, 1.0f), nullptr, nullptr);
             c.depth(fb, 1.0, nullptr);
             drawScene(r, fb, 300, false, 7);
         }},
        {"a clear inside an earlier one, masked or not",
         [&](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(1.0f, 0.0f, 0.0f, 1.0f), nullptr, nullptr);
             c.depth(fb, 1.0, nullptr);
             c.color(fb, vec4(0.0f, 1.0f, 1.0f, 0.0f), &inner, nullptr);
             c.depth(fb, 0.0, &inner);
             c.color(fb, vec4(0.3f), &band, redAlpha);
             drawScene(r, fb, 300, false, 8);
         }},
        {"a scissored draw, then one over every tile",
         [](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(0.1f, 0.2f, 0.3f, 1.0f), nullptr, nullptr);
             c.depth(fb, 0.6, nullptr);
             drawScene(r, fb, 300, true, 10);
             drawScene(r, fb, 400, false, 11);
         }},
        {"a scissored draw, then clears of part of the buffer, done now or deferred",
         [&](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(0.1f, 0.2f, 0.3f, 1.0f), nullptr, nullptr);
             c.depth(fb, 1.0, nullptr);
             drawScene(r, fb, 300, true, 12);
             c.depth(fb, 0.3, &band);  // does not cover the earlier clear: that one goes first
             drawScene(r, fb, 200, true, 13);
             fb.clearDepth(0.9, &inner);
             drawScene(r, fb, 300, false, 14);
         }},
        {"a scissored depth clear, then a scissored draw",
         [&](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.depth(fb, 0.4, &band);  // tiles partly inside it stay deferred after the draw
             drawScene(r, fb, 300, true, 15);
         }},
        {"a clear done now after a deferred one",
         [&](Renderer& r, Framebuffer& fb, const Clears& c) {
             c.color(fb, vec4(1.0f, 1.0f, 0.0f, 1.0f), nullptr, nullptr);
             c.depth(fb, 1.0, nullptr);
             fb.clearColor(vec4(0.0f, 0.0f, 0.0f, 1.0f), &inner);
             fb.clearDepth(0.1, &inner);
             drawScene(r, fb, 300, false, 9);
         }},
    };
    for (const auto& [name, scene] : scenes) {
        const Buffers now = run(scene, Now, 1);
        for (int threads : {1, 2, 8}) {
            const Buffers deferred = run(scene, Deferred, threads);
            EXPECT_EQ(deferred.color, now.color) << name << ", " << threads << " threads";
            EXPECT_EQ(deferred.depth, now.depth) << name << ", " << threads << " threads";
        }
    }
}

TEST(FastClear, StaysDeferredUntilADrawOrResolve) {
    Framebuffer fb = noisyBuffer();
    const Buffers before = read(fb);
    fb.deferClearColor(vec4(0.0f, 0.0f, 0.0f, 1.0f));
    fb.deferClearDepth(1.0);
    EXPECT_TRUE(fb.clearPending());
    // Nothing written yet.
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            ASSERT_EQ(0, std::memcmp(fb.color(x, y), &before.color[4 * (size_t(y) * W + x)], 4));
    EXPECT_EQ(storedDepth(fb), before.depth);
    Renderer r;
    r.resolveClears(fb);
    EXPECT_FALSE(fb.clearPending());
    Framebuffer expected = noisyBuffer();
    expected.clearColor(vec4(0.0f, 0.0f, 0.0f, 1.0f));
    expected.clearDepth(1.0);
    EXPECT_EQ(read(fb), read(expected));
    // On this thread, likewise.
    Framebuffer other = noisyBuffer();
    other.deferClearColor(vec4(0.0f, 0.0f, 0.0f, 1.0f));
    other.deferClearDepth(1.0);
    other.resolveClears();
    EXPECT_FALSE(other.clearPending());
    EXPECT_EQ(read(other), read(expected));
}

TEST(FastClear, EveryDrawAppliesThemWhateverItReturns) {
    Framebuffer expected = noisyBuffer();
    expected.clearColor(vec4(0.25f, 0.5f, 0.75f, 1.0f));
    expected.clearDepth(0.5);
    const Buffers want = read(expected);
    harness::ClipSpaceProgram prog;
    const std::vector<vec4> pos = {vec4(5, 5, 0, 1), vec4(6, 5, 0, 1), vec4(5, 6, 0, 1)};
    struct Case {
        const char* name;
        uint32_t count;
        IndexType indexType;
        bool emptyScissor;
        bool ok;
    };
    const std::vector<Case> cases = {
        {"no vertices", 0, IndexType::None, false, true},
        {"everything outside the view", 3, IndexType::None, false, true},
        {"an empty scissor", 3, IndexType::None, true, true},
        {"an indexed draw without indices (an Error)", 3, IndexType::UInt16, false, false},
    };
    for (const Case& c : cases) {
        Framebuffer fb = noisyBuffer();
        fb.deferClearColor(vec4(0.25f, 0.5f, 0.75f, 1.0f));
        fb.deferClearDepth(0.5);
        PipelineState st = harness::fullViewport(fb);
        st.scissorTest = c.emptyScissor;
        st.scissor = {10, 10, 0, 0};
        DrawCall dc;
        dc.count = c.count;
        dc.indexType = c.indexType;
        Renderer r;
        EXPECT_EQ(r.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok(), c.ok) << c.name;
        EXPECT_FALSE(fb.colorClearPending()) << c.name;
        EXPECT_TRUE(read(fb) == want) << c.name;
        r.resolveClears(fb);
        EXPECT_EQ(storedDepth(fb), want.depth) << c.name;
    }
}

TEST(FastClear, DepthOfTilesWithoutPrimitivesStaysDeferred) {
    // One small triangle in tile (1, 1): every other tile's depth memory keeps its old keys
    // after the draw, while the colour clear is applied everywhere.
    for (int threads : {1, 2, 8}) {
        SCOPED_TRACE(threads);
        ThreadPool pool(threads);
        Renderer r;
        r.setThreadPool(&pool);
        Framebuffer fb = noisyBuffer();
        const std::vector<uint32_t> old = storedDepth(fb);
        fb.deferClearColor(vec4(0.0f, 0.0f, 0.0f, 1.0f));
        fb.deferClearDepth(1.0);
        PipelineState st = harness::fullViewport(fb);
        st.depthTest = true;
        harness::ClipSpaceProgram prog;
        // A right triangle at window (80, 80) with legs of 20.25 pixels: no pixel centre on
        // an edge, those covered are x, y >= 80 with x + y <= 179.
        const Viewport& vp = st.viewport;
        const std::vector<vec4> pos = {harness::ndcFromWindow(vp, 80, 80, 0.5),
                                       harness::ndcFromWindow(vp, 100.25, 80, 0.5),
                                       harness::ndcFromWindow(vp, 80, 100.25, 0.5)};
        DrawCall dc;
        dc.count = 3;
        ASSERT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok());
        EXPECT_FALSE(fb.colorClearPending());
        EXPECT_TRUE(fb.clearPending());
        const uint32_t one = depthToKey(DepthFormat::D24S8, 1.0),
                       half = depthToKey(DepthFormat::D24S8, 0.5);
        const std::vector<uint32_t> stored = storedDepth(fb);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const size_t i = size_t(y) * W + size_t(x);
                const bool inTile = x >> 6 == 1 && y >> 6 == 1;
                const bool drawn = x >= 80 && y >= 80 && x + y <= 179;
                ASSERT_EQ(stored[i], drawn ? half : inTile ? one : old[i]) << x << "," << y;
                ASSERT_EQ(fb.depthKey(x, y), drawn ? half : one) << x << "," << y;
                ASSERT_EQ(fb.depth(x, y), keyToDepth(DepthFormat::D24S8, drawn ? half : one))
                    << x << "," << y;
                const uint8_t black[4] = {0, 0, 0, 255};
                if (!drawn) {
                    ASSERT_EQ(0, std::memcmp(fb.color(x, y), black, 4)) << x << "," << y;
                }
            }
        // A later draw into another tile applies the clear there first, and only there.
        const std::vector<vec4> far = {harness::ndcFromWindow(vp, 200, 10, 0.75),
                                       harness::ndcFromWindow(vp, 210.25, 10, 0.75),
                                       harness::ndcFromWindow(vp, 200, 20.25, 0.75)};
        ASSERT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(far), dc).ok());
        const std::vector<uint32_t> after = storedDepth(fb);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const size_t i = size_t(y) * W + size_t(x);
                const bool tile30 = x >> 6 == 3 && y >> 6 == 0;
                const bool drawn = x >= 200 && y >= 10 && x + y <= 219;
                if (tile30) {
                    ASSERT_EQ(after[i], drawn ? depthToKey(DepthFormat::D24S8, 0.75) : one)
                        << x << "," << y;
                } else {
                    ASSERT_EQ(after[i], stored[i]) << x << "," << y;
                }
            }
        r.resolveClears(fb);
        EXPECT_FALSE(fb.clearPending());
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                ASSERT_EQ(storedDepth(fb)[size_t(y) * W + size_t(x)], fb.depthKey(x, y));
    }
}

}  // namespace
}  // namespace sgl
