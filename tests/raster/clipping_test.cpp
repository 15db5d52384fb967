// SPDX-License-Identifier: MIT
// Clipping: triangles crossing the near plane, wholly behind the eye, with w near 0 or
// negative, and with coordinates of 1e30 and 1e38, compared with the reference's own
// Sutherland-Hodgman clipper; lines and points through the same cases. Nothing may crash, no
// NaN may reach the depth buffer, and no clipped polygon may cover a pixel twice.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <sstream>

#include "math/transform.h"
#include "raster/clipper.h"
#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

using harness::ClipSpaceProgram;
using ref::WinVertex;

constexpr int W = 160, H = 120;

/// Coverage slack (pixels): the pipeline stores clipped vertices as float clip coordinates
/// (relative error 2^-24) and clips x/y at its guard band (+-32768 px) where the reference
/// clips at NDC +-4, so its polygon edges may sit up to ~0.01 px from the reference's (32768 px
/// * 2^-23 from the rounding, plus 1/512 px per snapped end). Pixels whose centre is closer
/// than this to the reference outline may differ; all others must match.
constexpr double EdgeSlack = 1.0 / 32.0;

/// Depth slack. Depth is interpolated over the snapped triangle from the z of its unsnapped
/// vertices, so it departs from the triangle's exact depth plane by
///   sum_i lambda_i grad(z) . (p_i - snap(p_i))  <=  |grad z| * sqrt(2) / 512
/// (lambda_i >= 0 inside, summing to 1; the plane is affine, so this is exact, not a first
/// approximation). Thin, steep triangles have a large |grad z|, and the pipeline and the
/// reference cut different polygons (guard band vs NDC +-4), so instead of comparing the two
/// depths we compare each with the exact plane: the reference within the snapping bound, the
/// pipeline within |grad z| * DepthSlackPixels + 1e-6, where 0.01 px covers the snapping
/// (0.0028 px) plus the float rounding of clipped vertices at the guard band (32768 px * 2^-23
/// * sqrt(2) = 0.0055 px), and 1e-6 covers the float rounding of clipped z and the D32F store.
constexpr double DepthSlackPixels = 0.01;

struct ClipResult {
    int mismatches = 0;  ///< coverage differences farther than EdgeSlack from the outline
    int doubles = 0;     ///< pixels hit more than once
    int badDepth = 0;    ///< D32F keys that are NaN or outside [0, 1]
    int depthOff = 0;    ///< covered pixels whose depth is off the triangle's plane
    int refDepthOff = 0; ///< the same for the reference (a check of the reference itself)
    size_t covered = 0;  ///< reference fragments
    std::string first;
};

class ClipHarness {
public:
    ClipHarness()
        : fb_(std::move(Framebuffer::create(W, H, DepthFormat::D32F).value())),
          state_(harness::fullViewport(fb_)) {
        state_.depthTest = true;
        state_.depthFunc = CompareFunc::Always;
        state_.blend.enabled = true;  // count hits in red
        state_.blend.dstRgb = state_.blend.dstAlpha = BlendFactor::One;
        program_.color = vec4(1.0f / 255.0f, 0, 0, 0);
        view_.viewport = state_.viewport;
    }

    Framebuffer& fb() { return fb_; }

    ClipResult run(const vec4 (&clip)[3], DrawStats* statsOut = nullptr) {
        ClipResult res;
        fb_.clearColor(vec4(0, 0, 0, 0));
        fb_.clearDepth(1.0);
        const std::vector<vec4> pos = {clip[0], clip[1], clip[2]};
        DrawCall dc;
        dc.count = 3;
        Result<DrawStats> r = renderer_.draw(fb_, state_, program_, harness::makeAttribs(pos), dc);
        std::ostringstream msg;
        msg.precision(9);
        msg << "clip (" << clip[0] << ", " << clip[1] << ", " << clip[2] << ")";
        if (!r) {
            ++res.mismatches;
            res.first = "draw failed: " + r.error().toString() + " " + msg.str();
            return res;
        }
        if (statsOut) *statsOut = *r;

        const dvec4 v[3] = {dvec4(clip[0]), dvec4(clip[1]), dvec4(clip[2])};
        std::vector<WinVertex> outline;
        const std::vector<ref::Fragment> frags =
            ref::rasterClipTriangle(v, view_, harness::boundsOf(fb_), &outline);
        res.covered = frags.size();
        const ref::DepthPlane plane = ref::depthPlaneOf(outline);
        std::vector<double> z(size_t(W * H), NAN);
        for (const ref::Fragment& f : frags) z[size_t(f.y * W + f.x)] = f.z;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const int n = fb_.color(x, y)[0];
                const double want = z[size_t(y * W + x)];
                res.doubles += n > 1 ? 1 : 0;
                const float d = std::bit_cast<float>(fb_.depthKey(x, y));
                if (!(d >= 0.0f && d <= 1.0f)) ++res.badDepth;
                const bool differ = (n > 0) != !std::isnan(want);
                if (differ && !(!outline.empty() &&
                                ref::distanceToOutline(outline, x + 0.5, y + 0.5) < EdgeSlack)) {
                    if (res.mismatches++ == 0)
                        res.first = "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                    (n > 0 ? ") extra " : ") missing ") + msg.str();
                } else if (!differ && n > 0) {
                    // Both against the exact plane, clamped as the pipeline clamps window depth
                    // (clamping cannot increase a difference).
                    const double exact = plane.at(x + 0.5, y + 0.5);
                    const double g = plane.slope();
                    if (std::abs(want - exact) > g * std::sqrt(2.0) / 512.0 * (1 + 1e-9) + 1e-12)
                        ++res.refDepthOff;
                    const double ze = std::clamp(exact, 0.0, 1.0);
                    if (std::abs(double(d) - ze) > g * DepthSlackPixels + 1e-6 && ++res.depthOff == 1 &&
                        res.first.empty()) {
                        std::ostringstream m;
                        m.precision(9);
                        m << "depth at (" << x << ", " << y << ") " << d << ", plane " << ze
                          << ", reference " << want << ", |grad z| " << g << " " << msg.str();
                        res.first = m.str();
                    }
                }
            }
        return res;
    }

private:
    Framebuffer fb_;
    PipelineState state_;
    ClipSpaceProgram program_;
    ref::ViewTransform view_;
    Renderer renderer_;
};

void expectClean(const ClipResult& r, const std::string& what) {
    EXPECT_EQ(r.mismatches, 0) << what << ": " << r.first;
    EXPECT_EQ(r.doubles, 0) << what;
    EXPECT_EQ(r.badDepth, 0) << what;
    EXPECT_EQ(r.depthOff, 0) << what << ": " << r.first;
    EXPECT_EQ(r.refDepthOff, 0) << what << " (the reference's depth is off its own bound)";
}

TEST(Clipping, PerspectiveTrianglesCrossingTheNearPlaneMatchReference) {
    ClipHarness h;
    std::mt19937 rng(31);
    auto uni = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    const mat4 clipFromEye = perspectiveDegrees(70.0f, float(W) / H, 0.5f, 50.0f);
    size_t total = 0;
    int crossing = 0;
    for (int i = 0; i < 400; ++i) {
        vec4 c[3];
        // Eye z from 5 behind the eye to 40 ahead.
        for (vec4& v : c) v = clipFromEye * vec4(uni(-12, 12), uni(-9, 9), uni(-40, 5), 1.0f);
        crossing += ((c[0].z < -c[0].w) + (c[1].z < -c[1].w) + (c[2].z < -c[2].w)) % 3 != 0;
        const ClipResult r = h.run(c);
        total += r.covered;
        expectClean(r, "triangle " + std::to_string(i));
        if (i == 5) harness::dumpCounts("clip_perspective", h.fb());
    }
    EXPECT_GT(crossing, 100);
    EXPECT_GT(total, 100000u);
}

TEST(Clipping, WhollyBehindTheEyeDrawsNothing) {
    ClipHarness h;
    const mat4 clipFromEye = perspectiveDegrees(70.0f, float(W) / H, 0.5f, 50.0f);
    std::mt19937 rng(5);
    auto uni = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    for (int i = 0; i < 100; ++i) {
        vec4 c[3];
        // Behind the eye (eye z > 0); without clipping, the divide by the negative w would
        // mirror these onto the screen.
        for (vec4& v : c) v = clipFromEye * vec4(uni(-5, 5), uni(-5, 5), uni(0.01f, 10), 1.0f);
        DrawStats s;
        const ClipResult r = h.run(c, &s);
        EXPECT_EQ(r.covered, 0u);
        EXPECT_EQ(h.fb().color(W / 2, H / 2)[0], 0);
        EXPECT_EQ(harness::countRed(h.fb(), 0), W * H) << "triangle " << i;
        EXPECT_EQ(s.fragments, 0u);
        EXPECT_EQ(s.clippedAway, 1u);
    }
}

TEST(Clipping, WNearZeroAndNegativeMatchReference) {
    ClipHarness h;
    std::mt19937 rng(11);
    auto uni = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    const float ws[] = {1e-7f, 0.0f, -1e-7f, -1.0f, 1.0f, 1e-30f, -0.0f};
    size_t total = 0;
    for (int i = 0; i < 400; ++i) {
        vec4 c[3];
        for (vec4& v : c) {
            const float w = (rng() % 2) ? ws[rng() % 7] : uni(-1, 2);
            // z within the depth range often enough for the near/far planes to keep something.
            v = vec4(uni(-1.5f, 1.5f), uni(-1.5f, 1.5f), uni(-1, 1) * std::abs(w), w);
        }
        const ClipResult r = h.run(c);
        total += r.covered;
        expectClean(r, "triangle " + std::to_string(i));
    }
    EXPECT_GT(total, 100000u);
}

/// Draws clip-space triangles one at a time and compares each with the ray-cast reference
/// (castClipTriangle), which stays exact for any finite coordinates. A pixel is judged only
/// when the casts through its centre and through the 8 points EdgeSlack away agree, so pixels
/// near an edge are skipped. Returns the number of wrong pixels; `judged` counts covered ones.
int compareWithRayCasting(const std::vector<std::array<vec4, 3>>& tris, int& judged, std::string& first) {
    // Smaller than the other tests: nine casts per pixel are slow under sanitizers.
    constexpr int CastW = 80, CastH = 60;
    Framebuffer fb = std::move(Framebuffer::create(CastW, CastH, DepthFormat::D32F).value());
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.depthFunc = CompareFunc::Always;
    ClipSpaceProgram prog;
    ref::ViewTransform view;
    view.viewport = st.viewport;
    Renderer renderer;
    int wrong = 0;
    judged = 0;
    for (size_t t = 0; t < tris.size(); ++t) {
        fb.clearColor(vec4(0, 0, 0, 0));
        fb.clearDepth(1.0);
        const std::vector<vec4> pos(tris[t].begin(), tris[t].end());
        DrawCall dc;
        dc.count = 3;
        if (!renderer.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok()) return -1;
        const dvec4 v[3] = {dvec4(pos[0]), dvec4(pos[1]), dvec4(pos[2])};
        for (int y = 0; y < CastH; ++y)
            for (int x = 0; x < CastW; ++x) {
                double z = 0, zx0 = 0, zx1 = 0, zy0 = 0, zy1 = 0;
                const bool in = ref::castClipTriangle(v, view, x + 0.5, y + 0.5, z);
                bool clear = true;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        double zz;
                        const bool c = ref::castClipTriangle(v, view, x + 0.5 + dx * EdgeSlack,
                                                             y + 0.5 + dy * EdgeSlack, zz);
                        clear = clear && c == in;
                        if (dy == 0 && dx == -1) zx0 = zz;
                        if (dy == 0 && dx == 1) zx1 = zz;
                        if (dx == 0 && dy == -1) zy0 = zz;
                        if (dx == 0 && dy == 1) zy1 = zz;
                    }
                if (!clear) continue;
                const bool lit = fb.color(x, y)[0] == 255;
                const double d = double(std::bit_cast<float>(fb.depthKey(x, y)));
                // Depth within the snapping bound of the exact depth (see DepthSlackPixels),
                // |grad z| from the exact depths EdgeSlack either side.
                const double g = std::hypot(zx1 - zx0, zy1 - zy0) / (2 * EdgeSlack);
                const bool depthOk = !in || std::abs(d - std::clamp(z, 0.0, 1.0)) <= g * DepthSlackPixels + 1e-6;
                judged += in ? 1 : 0;
                if (lit != in || !depthOk) {
                    if (wrong++ == 0) {
                        std::ostringstream m;
                        m.precision(9);
                        m << "triangle " << t << " (" << pos[0] << ", " << pos[1] << ", " << pos[2]
                          << ") pixel (" << x << ", " << y << ") " << (lit != in ? (lit ? "extra" : "missing") : "depth")
                          << " depth " << d << " expected " << z;
                        first = m.str();
                    }
                }
            }
    }
    return wrong;
}

/// Triangles with vertices pushed out to +-big along x or y, or scaled by big in all of
/// x, y, z, w (the same point, tiny in NDC), and one covering the whole screen from +-big.
std::vector<std::array<vec4, 3>> hugeTriangles(float big, uint32_t seed) {
    std::mt19937 rng(seed);
    auto uni = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    std::vector<std::array<vec4, 3>> out;
    out.push_back({vec4(big, big, 0, 1), vec4(-big, big, 0, 1), vec4(0, -big, 0, 1)});
    out.push_back({vec4(big, 0.3f, 0.2f, 1), vec4(-big, 0.1f, -0.3f, 1), vec4(0.2f, -big, 0.1f, 1)});
    for (int i = 0; i < 40; ++i) {
        std::array<vec4, 3> c;
        for (vec4& v : c) v = vec4(uni(-0.9f, 0.9f), uni(-0.9f, 0.9f), uni(-0.9f, 0.9f), 1.0f);
        const int k = int(rng() % 3);
        switch (rng() % 4) {
            case 0: c[size_t(k)].x = (rng() % 2 ? big : -big); break;
            case 1: c[size_t(k)].y = (rng() % 2 ? big : -big); break;
            case 2: c[size_t(k)] = c[size_t(k)] * big; break;
            case 3:
                // Two vertices far out: their edge crosses the screen.
                c[size_t(k)].x = big;
                c[size_t(k + 1) % 3].x = -big;
                break;
        }
        out.push_back(c);
    }
    return out;
}

TEST(ClipReference, PolygonClippingAndRayCastingAgree) {
    // The two references, on moderate coordinates: pixels farther than EdgeSlack from the
    // clipped outline must agree on coverage, and depth within the snapping bound.
    std::mt19937 rng(23);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    ref::ViewTransform view;
    view.viewport = Viewport{0, 0, 64, 48};
    int judged = 0;
    for (int i = 0; i < 100; ++i) {
        dvec4 v[3];
        for (dvec4& p : v) {
            const double w = i % 2 ? uni(-1, 2) : uni(0.2, 2);
            p = dvec4(uni(-1.5, 1.5), uni(-1.5, 1.5), uni(-1.2, 1.2) * std::abs(w), w);
        }
        std::vector<WinVertex> outline;
        const auto frags = ref::rasterClipTriangle(v, view, {0, 0, 64, 48}, &outline);
        std::vector<double> z(64 * 48, NAN);
        for (const ref::Fragment& f : frags) z[size_t(f.y * 64 + f.x)] = f.z;
        const ref::DepthPlane plane = ref::depthPlaneOf(outline);
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) {
                double zc;
                const bool cast = ref::castClipTriangle(v, view, x + 0.5, y + 0.5, zc);
                const double zp = z[size_t(y * 64 + x)];
                if (!outline.empty() && ref::distanceToOutline(outline, x + 0.5, y + 0.5) < EdgeSlack) continue;
                ASSERT_EQ(cast, !std::isnan(zp)) << "triangle " << i << " pixel " << x << ", " << y;
                if (cast) {
                    ++judged;
                    EXPECT_NEAR(zc, zp, plane.slope() * std::sqrt(2.0) / 512 + 1e-12) << i;
                }
            }
    }
    EXPECT_GT(judged, 20000);
}

TEST(Clipping, LargeCoordinatesMatchRayCasting) {
    // GL 4.6 §2.3.4.1 asks for a working range of at least 2^32; these go well beyond it.
    for (float big : {1e5f, 4.3e9f, 1e12f}) {
        int judged = 0;
        std::string first;
        const int wrong = compareWithRayCasting(hugeTriangles(big, 13), judged, first);
        EXPECT_EQ(wrong, 0) << "coordinates " << big << ": " << first;
        EXPECT_GT(judged, 5000) << big;
    }
}

// Coordinates of 1e30 to 3.4e38: an edge between two such vertices crosses the screen, and a
// new vertex interpolated as A + t (B - A) would be off by ~1e14 clip units, far more than
// the guard band (the first triangle, which covers the screen, would cover half of it). The
// clipper intersects lines of (x, y, w) space instead; this checks it against ray casting.
TEST(Clipping, HugeCoordinatesMatchRayCasting) {
    for (float big : {1e30f, 1e38f, 3.4e38f}) {
        int judged = 0;
        std::string first;
        const int wrong = compareWithRayCasting(hugeTriangles(big, 13), judged, first);
        EXPECT_EQ(wrong, 0) << "coordinates " << big << ": " << first;
        EXPECT_GT(judged, 5000) << big;
    }
}

TEST(Clipping, HugeCoordinatesAreSafe) {
    // Whatever the image, 1e30..3.4e38 must not crash, hit a pixel twice or store a bad depth.
    ClipHarness h;
    for (float big : {1e30f, 1e38f, 3.4e38f})
        for (const auto& t : hugeTriangles(big, 14)) {
            const vec4 c[3] = {t[0], t[1], t[2]};
            const ClipResult r = h.run(c);
            EXPECT_EQ(r.doubles, 0);
            EXPECT_EQ(r.badDepth, 0);
        }
}

// ---------------------------------------------------------------------------------------------
// Lines and points.

/// Liang-Barsky in double against near, far and w > 0 (the x/y planes are not needed: the
/// pipeline clips lines to the viewport and the check below only looks inside it).
bool clipSegment(dvec4& a, dvec4& b) {
    double t0 = 0, t1 = 1;
    auto planes = {+[](const dvec4& p) { return p.z + p.w; }, +[](const dvec4& p) { return p.w - p.z; },
                   +[](const dvec4& p) { return p.w - 1e-12; }};
    for (auto d : planes) {
        const double da = d(a), db = d(b);
        if (da < 0 && db < 0) return false;
        if (da >= 0 && db >= 0) continue;
        const double t = da / (da - db);
        if (da < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
    const dvec4 a0 = a;
    a = a0 + (b - a0) * t0;
    b = a0 + (b - a0) * t1;
    return true;
}

double distanceToSegment(const WinVertex& a, const WinVertex& b, double x, double y) {
    return ref::distanceToOutline({a, b}, x, y);
}

TEST(Clipping, LinesCrossingTheNearPlaneStayOnTheirVisiblePart) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D32F).value());
    Renderer renderer;
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.depthFunc = CompareFunc::Always;
    ClipSpaceProgram prog;
    const mat4 clipFromEye = perspectiveDegrees(70.0f, float(W) / H, 0.5f, 50.0f);
    ref::ViewTransform view;
    view.viewport = st.viewport;
    std::mt19937 rng(17);
    auto uni = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    int drawnLines = 0;
    for (int i = 0; i < 300; ++i) {
        // One end in front of the near plane, the other behind the eye (or past it).
        const vec4 a = clipFromEye * vec4(uni(-4, 4), uni(-3, 3), uni(-20, -1), 1.0f);
        const vec4 b = clipFromEye * vec4(uni(-4, 4), uni(-3, 3), uni(-0.4f, 8), 1.0f);
        fb.clearColor(vec4(0, 0, 0, 0));
        fb.clearDepth(1.0);
        const std::vector<vec4> pos = {a, b};
        DrawCall dc;
        dc.topology = Topology::Lines;
        dc.count = 2;
        ASSERT_TRUE(renderer.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok());
        dvec4 ca(a), cb(b);
        ASSERT_TRUE(clipSegment(ca, cb));
        const WinVertex wa = ref::toWindow(ca, view), wb = ref::toWindow(cb, view);
        // Every fragment lies on the visible part: a width-1 line lights pixels whose centre is
        // within half a pixel of the segment along the minor axis, so within 0.75 px of it.
        int lit = 0, off = 0, badDepth = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                if (fb.color(x, y)[0] == 0) continue;
                ++lit;
                off += distanceToSegment(wa, wb, x + 0.5, y + 0.5) > 0.75 ? 1 : 0;
                const float d = std::bit_cast<float>(fb.depthKey(x, y));
                badDepth += (d >= 0.0f && d <= 1.0f) ? 0 : 1;
            }
        EXPECT_EQ(off, 0) << "line " << i << " lights pixels off its visible part";
        EXPECT_EQ(badDepth, 0) << "line " << i;
        // And it lights about one pixel per major-axis step of the part inside the screen:
        // clip the window segment to the screen and compare.
        double t0 = 0, t1 = 1;
        const double dx = wb.x - wa.x, dy = wb.y - wa.y;
        auto cut = [&](double p, double q) {  // keep p * t <= q
            if (p == 0) return q >= 0;
            const double t = q / p;
            if (p < 0) t0 = std::max(t0, t);
            else t1 = std::min(t1, t);
            return true;
        };
        const bool in = cut(-dx, wa.x) && cut(dx, W - wa.x) && cut(-dy, wa.y) && cut(dy, H - wa.y) && t0 < t1;
        const double major = in ? std::max(std::abs(dx), std::abs(dy)) * (t1 - t0) : 0.0;
        EXPECT_NEAR(lit, major, 2.0) << "line " << i;
        drawnLines += lit > 0;
    }
    EXPECT_GT(drawnLines, 150);
}

// ClipPlanes::outcode evaluates only the non-zero terms of forViewport's planes for finite
// positions: it must give the bits of the full dot products for every position, with
// viewports near and far from the origin, both clip-depth conventions, and components that
// are 0, -0, denormal, huge, infinite or NaN. A mutation that drops the w plane's offset or
// reads the wrong coefficient fails here.
TEST(Clipping, OutcodesEqualTheFullDotProducts) {
    std::mt19937 rng(77);
    const float special[] = {0.0f,     -0.0f,     1e-45f,  -1e-45f,  1e-30f, 1.0f,
                             -1.0f,    0.5f,      3.4e38f, -3.4e38f, 1e30f,  -1e30f,
                             INFINITY, -INFINITY, NAN,     2.0f,     -2.0f,  1e-38f};
    std::uniform_int_distribution<int> pick(0, int(std::size(special)) - 1), kind(0, 3);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f);
    std::uniform_real_distribution<float> big(-1e6f, 1e6f);
    const Viewport viewports[] = {{0, 0, 160, 120, 0.0f, 1.0f},
                                  {-5000, 300, 1920, 1080, 0.25f, 0.75f},
                                  {40000, -40000, 3, 7, 0.0f, 1.0f},
                                  {-2000000000, 2000000000, 16384, 1, 1.0f, 0.0f}};
    int checked = 0, inside = 0, outside = 0;
    for (const Viewport& vp : viewports)
        for (ClipDepth depth : {ClipDepth::NegativeOneToOne, ClipDepth::ZeroToOne}) {
            const ClipPlanes planes = ClipPlanes::forViewport(vp, depth);
            for (int n = 0; n < 20000; ++n) {
                float pos[4];
                for (float& c : pos) {
                    switch (kind(rng)) {
                        case 0:
                            c = special[pick(rng)];
                            break;
                        case 1:
                            c = big(rng);
                            break;
                        default:
                            c = u(rng);
                            break;
                    }
                }
                if (n % 3 == 0) pos[3] = std::abs(u(rng)) + 0.1f;  // mostly in front
                const uint32_t full = planes.outcodeFull(pos);
                ASSERT_EQ(planes.outcode(pos), full)
                    << "(" << pos[0] << ", " << pos[1] << ", " << pos[2] << ", " << pos[3]
                    << ") viewport x " << vp.x << " depth " << int(depth);
                ++checked;
                (full == 0 ? inside : outside)++;
            }
        }
    EXPECT_EQ(checked, 160000);
    EXPECT_GT(inside, 1000);  // both answers occur
    EXPECT_GT(outside, 1000);
}

// Lines take the front end's outcodes: both ends inside is drawn unclipped, both outside one
// plane is rejected without clipLine, and anything else goes to clipLine, which also rejects a
// segment that passes outside the volume between two planes.
TEST(Clipping, LineOutcodesAcceptRejectOrClip) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D24S8).value());
    Renderer renderer;
    const PipelineState st = harness::fullViewport(fb);
    ClipSpaceProgram prog;
    auto draw = [&](vec4 a, vec4 b) {
        fb.clearColor(vec4(0, 0, 0, 0));
        const std::vector<vec4> pos = {a, b};
        DrawCall dc;
        dc.topology = Topology::Lines;
        dc.count = 2;
        const Result<DrawStats> r = renderer.draw(fb, st, prog, harness::makeAttribs(pos), dc);
        EXPECT_TRUE(r.ok());
        return r.ok() ? *r : DrawStats{};
    };
    auto lit = [&] {
        int n = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) n += fb.color(x, y)[0] != 0 ? 1 : 0;
        return n;
    };
    // Inside: from x = -0.5 to 0.5 in NDC, a horizontal line of W / 2 pixels.
    DrawStats s = draw(vec4(-0.5f, 0.1f, 0.0f, 1.0f), vec4(0.5f, 0.1f, 0.0f, 1.0f));
    EXPECT_EQ(s.clippedAway, 0u);
    EXPECT_NEAR(lit(), W / 2, 1);
    // Both beyond the far plane (x and y are clipped only at the guard band, far off screen).
    s = draw(vec4(-0.5f, 0.1f, 2.0f, 1.0f), vec4(0.5f, 0.1f, 1.5f, 1.0f));
    EXPECT_EQ(s.clippedAway, 1u);
    EXPECT_EQ(lit(), 0);
    // One end beyond the far plane, the other beyond the right guard band (x = 1000 w): inside
    // the far plane only where x >= 667 w, past the guard band (about 410 w at this width), so
    // no part is inside both.
    s = draw(vec4(0.0f, 0.1f, 1.2f, 1.0f), vec4(1000.0f, 0.1f, 0.9f, 1.0f));
    EXPECT_EQ(s.clippedAway, 1u);
    EXPECT_EQ(lit(), 0);
    // One end beyond the far plane, the other inside: clipped to its visible part.
    s = draw(vec4(-0.5f, 0.1f, 1.2f, 1.0f), vec4(0.5f, 0.1f, 0.8f, 1.0f));
    EXPECT_EQ(s.clippedAway, 0u);
    EXPECT_GT(lit(), 10);
    EXPECT_LT(lit(), W / 2);
}

TEST(Clipping, LineToAHugeEndpointDrawsItsVisiblePart) {
    // b + lambda a for lambda >= 0 is the segment from b to k a for any k > 0 large enough:
    // with a behind the eye (w < 0) the visible part ends where w reaches 0, at lambda = 1,
    // so segments to 1e6 a and to 1e38 a must light the same pixels. Interpolating the
    // clipped end from the 1e38 end cancels (w = 0: nothing, or garbage).
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D32F).value());
    Renderer renderer;
    PipelineState st = harness::fullViewport(fb);
    ClipSpaceProgram prog;
    std::mt19937 rng(29);
    auto uni = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    int drawn = 0;
    for (int i = 0; i < 50; ++i) {
        const vec4 b(uni(-0.8f, 0.8f), uni(-0.8f, 0.8f), uni(-0.5f, 0.5f), 1.0f);
        const vec4 a(uni(-0.5f, 0.5f), uni(-0.5f, 0.5f), uni(-0.5f, 0.5f), uni(-2.0f, -0.5f));
        // Both directions: the huge end first and second.
        Image images[4];
        for (int k = 0; k < 4; ++k) {
            const float scale = k % 2 == 0 ? 1e6f : 1e38f;
            const std::vector<vec4> pos = k < 2 ? std::vector<vec4>{b, a * scale} : std::vector<vec4>{a * scale, b};
            fb.clearColor(vec4(0, 0, 0, 0));
            DrawCall dc;
            dc.topology = Topology::Lines;
            dc.count = 2;
            ASSERT_TRUE(renderer.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok());
            images[k] = fb.readColor();
        }
        EXPECT_TRUE(images[0] == images[1]) << "line " << i << ", huge end second";
        EXPECT_TRUE(images[2] == images[3]) << "line " << i << ", huge end first";
        drawn += harness::countRed(fb, 255) > 0;
    }
    EXPECT_EQ(drawn, 50);
}

TEST(Clipping, PointsOutsideOrWithBadWAreDiscarded) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D32F).value());
    Renderer renderer;
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.pointSize = 3;
    ClipSpaceProgram prog;
    const std::vector<vec4> pos = {
        vec4(0, 0, 0, 0),        vec4(0, 0, 0, -1),     vec4(0.1f, 0, 0, 1e-7f),
        vec4(0, 0, 2, 1),        vec4(0, 0, -2, 1),     vec4(1e30f, 0, 0, 1),
        vec4(0, 1e38f, 0, 1),    vec4(0, 0, 0, -1e-7f), vec4(-0.5f, -0.5f, -0.5f, -1),
        vec4(0.5f, 0.5f, 0, 1),  // the one visible point: window (120, 90)
    };
    fb.clearColor(vec4(0, 0, 0, 0));
    fb.clearDepth(1.0);
    DrawCall dc;
    dc.topology = Topology::Points;
    dc.count = uint32_t(pos.size());
    Result<DrawStats> r = renderer.draw(fb, st, prog, harness::makeAttribs(pos), dc);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->clippedAway, pos.size() - 1);
    EXPECT_EQ(r->fragments, 9u);
    EXPECT_EQ(harness::countRed(fb, 255), 9);
    for (int y = 89; y <= 91; ++y)
        for (int x = 119; x <= 121; ++x) EXPECT_EQ(fb.color(x, y)[0], 255) << x << ", " << y;
}

TEST(Clipping, LinesWithBadWOrHugeCoordinatesAreSafe) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D32F).value());
    Renderer renderer;
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    st.depthFunc = CompareFunc::Always;
    st.lineWidth = 3;
    ClipSpaceProgram prog;
    std::mt19937 rng(19);
    auto uni = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    const float special[] = {0.0f, -0.0f, 1e-7f, -1e-7f, -1.0f, 1e30f, 1e38f, -1e38f};
    std::vector<vec4> pos;
    for (int i = 0; i < 2000; ++i) {
        vec4 v(uni(-2, 2), uni(-2, 2), uni(-1, 1), uni(-1, 2));
        for (int k = 0; k < 4; ++k)
            if (rng() % 4 == 0) v[k] = special[rng() % 8];
        pos.push_back(v);
    }
    fb.clearColor(vec4(0, 0, 0, 0));
    fb.clearDepth(1.0);
    for (Topology t : {Topology::Lines, Topology::LineStrip, Topology::Points, Topology::Triangles}) {
        DrawCall dc;
        dc.topology = t;
        dc.count = uint32_t(pos.size());
        ASSERT_TRUE(renderer.draw(fb, st, prog, harness::makeAttribs(pos), dc).ok());
    }
    harness::dumpImage("clip_bad_lines", fb);
    int bad = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const float d = std::bit_cast<float>(fb.depthKey(x, y));
            bad += (d >= 0.0f && d <= 1.0f) ? 0 : 1;
        }
    EXPECT_EQ(bad, 0);
}

}  // namespace
}  // namespace sgl
