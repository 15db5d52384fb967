// SPDX-License-Identifier: MIT
// Triangle coverage and depth of the pipeline against the reference rasterizer, pixel for
// pixel, on seeded random triangles of every awkward kind: tiny, huge, degenerate, slivers,
// vertices on pixel centres and on the sub-pixel grid, and pairs sharing an edge.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <sstream>

#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

using harness::ClipSpaceProgram;
using ref::Fragment;
using ref::WinVertex;

/// A triangle in window coordinates as a test generates it (before the float round trip
/// through NDC).
using WinTri = std::array<dvec3, 3>;

struct Config {
    const char* name;
    int fbWidth, fbHeight;
    Viewport viewport;
};

// A: a non-power-of-two framebuffer (4 x 3 tiles, ragged right and top); B: viewport scales
// that are powers of two, so vertices put on pixel centres or the 1/256 grid survive the round
// trip through float NDC exactly; C: a viewport smaller than the framebuffer, which must clip
// huge triangles to its rectangle.
const Config Configs[] = {
    {"Ragged", 200, 136, {0, 0, 200, 136}},
    {"PowerOfTwo", 256, 128, {0, 0, 256, 128}},
    {"InsetViewport", 200, 136, {8, 4, 128, 128}},
};

enum class Kind { General, Tiny, Huge, Degenerate, Sliver, OnCentres, OnGrid, SnapTies };
const char* kindName(Kind k) {
    switch (k) {
        case Kind::General: return "General";
        case Kind::Tiny: return "Tiny";
        case Kind::Huge: return "Huge";
        case Kind::Degenerate: return "Degenerate";
        case Kind::Sliver: return "Sliver";
        case Kind::OnCentres: return "OnCentres";
        case Kind::OnGrid: return "OnGrid";
        case Kind::SnapTies: return "SnapTies";
    }
    return "?";
}

/// Generates triangles of one kind for a framebuffer of w x h pixels.
class TriangleMaker {
public:
    TriangleMaker(uint32_t seed, int w, int h) : rng_(seed), w_(w), h_(h) {}

    WinTri make(Kind k) {
        WinTri t;
        switch (k) {
            case Kind::General:
                for (dvec3& v : t) v = dvec3(uni(-20, w_ + 20), uni(-20, h_ + 20), uni(0, 1));
                break;
            case Kind::Tiny: {
                // Within a box of 0.05 to 2 pixels: most cover zero or one centre.
                const double s = uni(0.05, 2.0), cx = uni(0, w_), cy = uni(0, h_);
                for (dvec3& v : t) v = dvec3(cx + uni(-s, s), cy + uni(-s, s), uni(0, 1));
                break;
            }
            case Kind::Huge:
                // Far larger than the framebuffer, crossing every tile border.
                for (dvec3& v : t) v = dvec3(uni(-4 * w_, 5 * w_), uni(-4 * h_, 5 * h_), uni(0, 1));
                break;
            case Kind::Degenerate: {
                // Zero area after snapping: repeated vertices, or three points on one line
                // through the 1/256 grid.
                const dvec3 a(gridCoord(-10, w_ + 10), gridCoord(-10, h_ + 10), uni(0, 1));
                const int mode = int(rng_() % 3);
                if (mode == 0) {
                    t = {a, a, dvec3(uni(0, w_), uni(0, h_), uni(0, 1))};
                } else if (mode == 1) {
                    t = {a, a, a};
                } else {
                    const double dx = double(int(rng_() % 801) - 400) / 256.0;
                    const double dy = double(int(rng_() % 801) - 400) / 256.0;
                    const double k1 = double(int(rng_() % 81) - 40), k2 = double(int(rng_() % 81) - 40);
                    t = {a, dvec3(a.x + k1 * dx, a.y + k1 * dy, uni(0, 1)),
                         dvec3(a.x + k2 * dx, a.y + k2 * dy, uni(0, 1))};
                }
                break;
            }
            case Kind::Sliver: {
                // Two far-apart vertices and a third a few 1/256 steps off the line between
                // them: long, nearly zero-area triangles whose edges graze many centres.
                // Half of them with a and b on pixel centres, so the long edge runs through
                // centres and the fill rule decides them.
                dvec3 a(uni(-10, w_ + 10), uni(-10, h_ + 10), uni(0, 1));
                dvec3 b(uni(-10, w_ + 10), uni(-10, h_ + 10), uni(0, 1));
                if (rng_() % 2) {
                    a = dvec3(std::floor(a.x) + 0.5, std::floor(a.y) + 0.5, a.z);
                    b = dvec3(std::floor(b.x) + 0.5, std::floor(b.y) + 0.5, b.z);
                }
                const double s = uni(0, 1), len = std::hypot(b.x - a.x, b.y - a.y);
                const double off = uni(-4, 4) / 256.0 / std::max(len, 1e-9);
                t = {a, b,
                     dvec3(a.x + s * (b.x - a.x) - off * (b.y - a.y),
                           a.y + s * (b.y - a.y) + off * (b.x - a.x), uni(0, 1))};
                break;
            }
            case Kind::OnCentres: {
                // Vertices exactly on pixel centres, so edges run through rows of centres.
                const int span = (rng_() % 2) ? 12 : w_;
                const int cx = int(rng_() % unsigned(w_)), cy = int(rng_() % unsigned(h_));
                for (dvec3& v : t)
                    v = dvec3(cx + int(rng_() % unsigned(2 * span)) - span + 0.5,
                              cy + int(rng_() % unsigned(2 * span)) - span + 0.5, uni(0, 1));
                break;
            }
            case Kind::OnGrid: {
                // On the 1/256 grid, half of them on whole pixel corners.
                const bool corners = rng_() % 2;
                for (dvec3& v : t) {
                    v = dvec3(gridCoord(-8, w_ + 8), gridCoord(-8, h_ + 8), uni(0, 1));
                    if (corners) v = dvec3(std::round(v.x), std::round(v.y), v.z);
                }
                break;
            }
            case Kind::SnapTies:
                // Exactly halfway between grid points: the snap must round the way the
                // reference does (ties to even).
                for (dvec3& v : t)
                    v = dvec3(gridCoord(-8, w_ + 8) + 0.5 / 256.0,
                              gridCoord(-8, h_ + 8) + 0.5 / 256.0, uni(0, 1));
                break;
        }
        return t;
    }

private:
    double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
    double gridCoord(double lo, double hi) { return std::round(uni(lo, hi) * 256.0) / 256.0; }

    std::mt19937 rng_;
    int w_, h_;
};

/// Draws triangles one at a time into a framebuffer and compares each with the reference.
class OracleComparer {
public:
    OracleComparer(const Config& c, DepthFormat format)
        : config_(c), format_(format),
          fb_(std::move(Framebuffer::create(c.fbWidth, c.fbHeight, format).value())) {
        const Viewport& vp = c.viewport;
        bounds_ = {std::max(0, vp.x), std::max(0, vp.y), std::min(c.fbWidth, vp.x + vp.width),
                   std::min(c.fbHeight, vp.y + vp.height)};
    }

    Framebuffer& framebuffer() { return fb_; }

    /// The window vertices the pipeline will see for `t` (after float NDC).
    void toPipeline(const WinTri& t, std::vector<vec4>& ndc, WinVertex (&w)[3]) const {
        ndc.resize(3);
        for (int i = 0; i < 3; ++i) {
            ndc[size_t(i)] = harness::ndcFromWindow(config_.viewport, t[i].x, t[i].y, t[i].z);
            w[i] = harness::windowOfNdc(config_.viewport, ndc[size_t(i)]);
        }
    }

    /// Draws `t` alone and compares. Returns "" or a description of the first difference.
    /// `covered` gets the number of reference fragments.
    std::string check(const WinTri& t, size_t& covered) {
        std::vector<vec4> ndc;
        WinVertex w[3];
        toPipeline(t, ndc, w);
        const std::vector<Fragment> expected = ref::rasterTriangle(w, bounds_);
        covered = expected.size();

        fb_.clearColor(vec4(0, 0, 0, 0));
        fb_.clearDepth(1.0);
        PipelineState st;
        st.viewport = config_.viewport;
        st.depthTest = true;
        st.depthFunc = CompareFunc::Always;  // every covered fragment stores its depth
        ClipSpaceProgram prog;
        const VertexAttribs attribs = harness::makeAttribs(ndc);
        DrawCall dc;
        dc.count = 3;
        Result<DrawStats> r = renderer_.draw(fb_, st, prog, attribs, dc);
        std::ostringstream msg;
        msg.precision(17);
        auto describe = [&] {
            msg << " triangle (window) ";
            for (const WinVertex& v : w) msg << "(" << v.x << ", " << v.y << ", " << v.z << ") ";
            return msg.str();
        };
        if (!r) return "draw failed: " + r.error().toString() + describe();

        expectedZ_.assign(size_t(fb_.width()) * size_t(fb_.height()), NAN);
        for (const Fragment& f : expected) expectedZ_[size_t(f.y) * size_t(fb_.width()) + size_t(f.x)] = f.z;
        int wrong = 0;
        for (int y = 0; y < fb_.height(); ++y) {
            for (int x = 0; x < fb_.width(); ++x) {
                const double z = expectedZ_[size_t(y) * size_t(fb_.width()) + size_t(x)];
                const bool want = !std::isnan(z);
                const bool got = fb_.color(x, y)[0] == 255;
                if (want != got) {
                    if (wrong++ == 0)
                        msg << "pixel (" << x << ", " << y << ") " << (want ? "missing" : "extra");
                } else if (want && !ref::depthKeyMatches(format_, fb_.depthKey(x, y), z)) {
                    if (wrong++ == 0)
                        msg << "pixel (" << x << ", " << y << ") depth key " << fb_.depthKey(x, y)
                            << " (z " << fb_.depth(x, y) << "), reference z " << z << " key "
                            << depthToKey(format_, z);
                }
            }
        }
        if (wrong == 0 && r->fragments != expected.size()) {
            ++wrong;
            msg << "DrawStats::fragments " << r->fragments << " != " << expected.size();
        }
        if (wrong == 0) return "";
        msg << " (" << wrong << " pixels differ)";
        return describe();
    }

private:
    Config config_;
    DepthFormat format_;
    Framebuffer fb_;
    ref::Bounds bounds_;
    Renderer renderer_;
    std::vector<double> expectedZ_;
};

// ---------------------------------------------------------------------------------------------
// The reference itself, on cases small enough to check by hand.

TEST(ReferenceRaster, RectangleOnPixelCornersCoversItsPixels) {
    // [0, 4] x [0, 3] as two triangles: 12 pixels, each exactly once.
    const WinVertex a{0, 0, 0}, b{4, 0, 0}, c{4, 3, 0}, d{0, 3, 0};
    const WinVertex t1[3] = {a, b, c}, t2[3] = {a, c, d};
    std::vector<int> hits(16 * 16, 0);
    for (const auto* t : {&t1, &t2})
        for (const Fragment& f : ref::rasterTriangle(*t, {0, 0, 16, 16})) ++hits[size_t(f.y * 16 + f.x)];
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            EXPECT_EQ(hits[size_t(y * 16 + x)], (x < 4 && y < 3) ? 1 : 0) << x << ", " << y;
}

TEST(ReferenceRaster, CentresOnEdgesGoToLeftAndBottomEdges) {
    // [0.5, 4.5] x [0.5, 3.5]: every boundary passes through centres. Counter-clockwise the
    // left edge (x = 0.5) runs down and the bottom edge (y = 0.5) runs towards +x: they own
    // their centres; the right and top edges do not. Columns 0..3, rows 0..2.
    const WinVertex a{0.5, 0.5, 0}, b{4.5, 0.5, 0}, c{4.5, 3.5, 0}, d{0.5, 3.5, 0};
    const WinVertex t1[3] = {a, b, c}, t2[3] = {c, d, a};  // diagonal a-c is shared
    std::vector<int> hits(8 * 8, 0);
    for (const auto* t : {&t1, &t2})
        for (const Fragment& f : ref::rasterTriangle(*t, {0, 0, 8, 8})) ++hits[size_t(f.y * 8 + f.x)];
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            EXPECT_EQ(hits[size_t(y * 8 + x)], (x <= 3 && y <= 2) ? 1 : 0) << x << ", " << y;
}

TEST(ReferenceRaster, SnapsToNearestWithTiesToEven) {
    EXPECT_EQ(ref::snap(0.5 / 256), 0);
    EXPECT_EQ(ref::snap(1.5 / 256), 2);
    EXPECT_EQ(ref::snap(2.5 / 256), 2);
    EXPECT_EQ(ref::snap(-0.5 / 256), 0);
    EXPECT_EQ(ref::snap(-1.5 / 256), -2);
    EXPECT_EQ(ref::snap(1.4 / 256), 1);
    EXPECT_EQ(ref::snap(-1.6 / 256), -2);
    EXPECT_EQ(ref::snap(3.0), 768);
}

TEST(ReferenceRaster, WindingDoesNotMatterAndDepthIsBarycentric) {
    const WinVertex ccw[3] = {{1, 1, 0.0}, {9, 1, 0.5}, {1, 9, 1.0}};
    const WinVertex cw[3] = {ccw[0], ccw[2], ccw[1]};
    const auto a = ref::rasterTriangle(ccw, {0, 0, 16, 16});
    const auto b = ref::rasterTriangle(cw, {0, 0, 16, 16});
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].x, b[i].x);
        EXPECT_EQ(a[i].y, b[i].y);
        // z = (x - 1) / 16 + (y - 1) / 8 on this triangle.
        EXPECT_NEAR(a[i].z, (a[i].x + 0.5 - 1) / 16 + (a[i].y + 0.5 - 1) / 8, 1e-15);
        EXPECT_NEAR(b[i].z, a[i].z, 1e-15);
    }
}

TEST(ReferenceRaster, ClipPolygonKeepsInsideAndCutsNear) {
    // A triangle half behind the near plane (z < -w): the clipped part has z >= -w everywhere.
    const std::vector<dvec4> tri = {dvec4(-0.5, -0.5, -3, 1), dvec4(0.5, -0.5, 0, 1), dvec4(0, 0.5, 0, 1)};
    const std::vector<dvec4> poly = ref::clipPolygon(tri, ClipDepth::NegativeOneToOne);
    ASSERT_EQ(poly.size(), 4u);
    for (const dvec4& p : poly) EXPECT_GE(p.z + p.w, -1e-12);
    EXPECT_TRUE(ref::clipPolygon({dvec4(0, 0, 0, -1), dvec4(1, 0, 0, -1), dvec4(0, 1, 0, -1)},
                                 ClipDepth::NegativeOneToOne)
                    .empty());
}

// ---------------------------------------------------------------------------------------------
// The pipeline against the reference.

TEST(Coverage, FillRuleOnPixelCentreRectangle) {
    // The hand-checked case above, drawn by the pipeline.
    Framebuffer fb = std::move(Framebuffer::create(8, 8, DepthFormat::None).value());
    fb.clearColor(vec4(0, 0, 0, 0));
    const Viewport vp{0, 0, 8, 8};
    std::vector<vec4> pos;
    for (const dvec3& p : {dvec3(0.5, 0.5, 0), dvec3(4.5, 0.5, 0), dvec3(4.5, 3.5, 0),
                           dvec3(4.5, 3.5, 0), dvec3(0.5, 3.5, 0), dvec3(0.5, 0.5, 0)})
        pos.push_back(harness::ndcFromWindow(vp, p.x, p.y, 0.5));
    PipelineState st = harness::fullViewport(fb);
    st.blend.enabled = true;  // count hits: 1/255 per fragment, added
    st.blend.dstRgb = st.blend.dstAlpha = BlendFactor::One;
    ClipSpaceProgram prog;
    prog.color = vec4(1.0f / 255.0f, 0, 0, 0);
    DrawCall dc;
    dc.count = 6;
    Renderer r;
    ASSERT_TRUE(r.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok());
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            EXPECT_EQ(fb.color(x, y)[0], (x <= 3 && y <= 2) ? 1 : 0) << x << ", " << y;
}

TEST(Coverage, PowerOfTwoViewportKeepsGridPointsExact) {
    // The premise of the OnCentres / OnGrid / SnapTies cases: such vertices reach the
    // rasterizer unchanged.
    const Viewport vp = Configs[1].viewport;
    for (double x : {0.5, 17.5, 255.5, -300.0 + 1.0 / 256, 1000.0 + 3.5 / 256}) {
        const WinVertex w = harness::windowOfNdc(vp, harness::ndcFromWindow(vp, x, x, 0.25));
        EXPECT_EQ(w.x, x);
        EXPECT_EQ(w.y, x);
    }
}

class CoverageVsOracle
    : public ::testing::TestWithParam<std::tuple<int, Kind, DepthFormat>> {};

TEST_P(CoverageVsOracle, MatchesPixelForPixel) {
    const auto [configIndex, kind, format] = GetParam();
    const Config& config = Configs[configIndex];
    const bool gridKind = kind == Kind::OnCentres || kind == Kind::OnGrid || kind == Kind::SnapTies;

    OracleComparer cmp(config, format);
    TriangleMaker maker(uint32_t(1000 * configIndex + 10 * int(kind) + int(format)),
                        config.fbWidth, config.fbHeight);
    const int count = gridKind || kind == Kind::Sliver ? 300 : 120;
    size_t total = 0;
    int failures = 0;
    for (int i = 0; i < count; ++i) {
        size_t covered = 0;
        const std::string diff = cmp.check(maker.make(kind), covered);
        total += covered;
        if (!diff.empty()) {
            ++failures;
            if (failures <= 5) ADD_FAILURE() << "triangle " << i << ": " << diff;
        }
    }
    EXPECT_EQ(failures, 0) << "of " << count << " triangles";
    if (kind == Kind::Degenerate)
        EXPECT_EQ(total, 0u);
    else
        EXPECT_GT(total, size_t(count / 5)) << "the case covers too few pixels to test much";
}

std::string paramName(const ::testing::TestParamInfo<CoverageVsOracle::ParamType>& info) {
    const auto [c, k, f] = info.param;
    return std::string(Configs[c].name) + "_" + kindName(k) + "_" +
           (f == DepthFormat::D24S8 ? "D24" : "D32F");
}

INSTANTIATE_TEST_SUITE_P(
    AnyViewport, CoverageVsOracle,
    ::testing::Combine(::testing::Values(0, 1, 2),
                       ::testing::Values(Kind::General, Kind::Tiny, Kind::Huge, Kind::Degenerate,
                                         Kind::Sliver),
                       ::testing::Values(DepthFormat::D24S8, DepthFormat::D32F)),
    paramName);
// The exact-grid kinds only mean something where the viewport scale is a power of two.
INSTANTIATE_TEST_SUITE_P(
    ExactGrid, CoverageVsOracle,
    ::testing::Combine(::testing::Values(1),
                       ::testing::Values(Kind::OnCentres, Kind::OnGrid, Kind::SnapTies),
                       ::testing::Values(DepthFormat::D24S8, DepthFormat::D32F)),
    paramName);

TEST(Coverage, SharedEdgesMatchOracleAndNeverOverlap) {
    // Pairs (a, b, c) and (c, b, d) sharing edge b-c with d across it: each triangle matches
    // the reference, and together they light no pixel twice (the fill rule gives every centre
    // on b-c to exactly one of them).
    const Config& config = Configs[1];
    OracleComparer cmp(config, DepthFormat::D32F);
    Framebuffer sum = std::move(Framebuffer::create(config.fbWidth, config.fbHeight, DepthFormat::None).value());
    std::mt19937 rng(77);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    auto grid = [&](double lo, double hi) { return std::round(uni(lo, hi) * 4.0) / 4.0 + 0.5; };
    Renderer r;
    PipelineState st = harness::fullViewport(sum);
    st.blend.enabled = true;
    st.blend.dstRgb = st.blend.dstAlpha = BlendFactor::One;
    ClipSpaceProgram prog;
    prog.color = vec4(1.0f / 255.0f, 0, 0, 0);
    for (int i = 0; i < 120; ++i) {
        // Half on quarter-pixel positions offset to centres, so the shared edge often runs
        // through centres; half arbitrary.
        const bool onGrid = i % 2 == 0;
        auto coord = [&](double lo, double hi) { return onGrid ? grid(lo, hi) : uni(lo, hi); };
        const dvec3 b(coord(0, 256), coord(0, 128), uni(0, 1));
        const dvec3 c(coord(0, 256), coord(0, 128), uni(0, 1));
        const dvec3 m = (b + c) * 0.5, n(-(c.y - b.y), c.x - b.x, 0.0);
        const double s1 = uni(0.05, 1.5), s2 = uni(0.05, 1.5);
        const dvec3 a(m.x + s1 * n.x, m.y + s1 * n.y, uni(0, 1));
        const dvec3 d(m.x - s2 * n.x, m.y - s2 * n.y, uni(0, 1));
        size_t covered;
        const WinTri t1 = {a, b, c}, t2 = {c, b, d};
        EXPECT_EQ(cmp.check(t1, covered), "") << "pair " << i;
        EXPECT_EQ(cmp.check(t2, covered), "") << "pair " << i;

        std::vector<vec4> pos(6);
        WinVertex w[3];
        std::vector<vec4> ndc;
        cmp.toPipeline(t1, ndc, w);
        std::copy(ndc.begin(), ndc.end(), pos.begin());
        cmp.toPipeline(t2, ndc, w);
        std::copy(ndc.begin(), ndc.end(), pos.begin() + 3);
        sum.clearColor(vec4(0, 0, 0, 0));
        DrawCall dc;
        dc.count = 6;
        ASSERT_TRUE(r.draw(sum, st, prog, harness::makeAttribs(pos), dc).ok());
        EXPECT_EQ(harness::countRed(sum, 2), 0) << "pair " << i << " overlaps";
    }
}

}  // namespace
}  // namespace sgl
