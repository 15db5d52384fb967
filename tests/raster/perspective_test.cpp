// SPDX-License-Identifier: MIT
// Perspective-correct interpolation: a checkerboard computed per fragment from interpolated
// (u, v) on a strongly tilted quad, against (u, v) found analytically by intersecting the ray
// through each pixel centre with the quad's plane. Screen-linear (noperspective) interpolation
// must visibly fail the same comparison, so the test can tell the two apart.
#include <gtest/gtest.h>

#include <cmath>

#include "math/transform.h"
#include "raster/pipeline.h"
#include "reference_raster.h"

namespace sgl {
namespace {

using harness::ClipSpaceProgram;

constexpr int W = 192, H = 144;
constexpr int Checks = 8;  ///< checker cells per unit of u and of v

/// 0 or 1: the checker cell of (u, v); -1 outside the quad.
int checker(double u, double v) {
    if (u < 0 || u > 1 || v < 0 || v > 1) return -1;
    return (int(std::floor(u * Checks)) + int(std::floor(v * Checks))) & 1;
}

/// The quad Q(u, v) = origin + u * du + v * dv in eye space, seen through `clipFromEye`.
struct TiltedQuad {
    dvec3 origin, du, dv;

    /// (u, v) where the ray through window point (x, y) meets the quad's plane; false when
    /// it meets it behind the eye or not at all.
    bool uvAt(const mat4& clipFromEye, double x, double y, double& u, double& v) const {
        // Eye-space ray direction for NDC (xn, yn) of a perspective matrix: x_eye / -z_eye =
        // xn / P[0][0], y_eye / -z_eye = yn / P[1][1] (the matrix has no skew or offset).
        const double xn = x / (W * 0.5) - 1.0, yn = y / (H * 0.5) - 1.0;
        const dvec3 d(xn / double(clipFromEye[0][0]), yn / double(clipFromEye[1][1]), -1.0);
        const dvec3 n = cross(du, dv);
        const double denom = dot(n, d);
        if (denom == 0.0) return false;
        const double t = dot(n, origin) / denom;
        if (!(t > 0.0)) return false;
        // Solve p - origin = u du + v dv with the dual basis of (du, dv) in their plane.
        const dvec3 p = d * t - origin;
        const double a = dot(du, du), b = dot(du, dv), c = dot(dv, dv);
        const double pu = dot(p, du), pv = dot(p, dv), det = a * c - b * b;
        u = (pu * c - pv * b) / det;
        v = (pv * a - pu * b) / det;
        return true;
    }
};

/// Boundary slack: a pixel is judged only when the expected checker value is the same at its
/// centre and at the 8 points 0.1 px away (axis and diagonal). Interpolated (u, v) carry float
/// error around 1e-6 and the clip positions are float-rounded, which moves a boundary by far
/// less than 0.1 px; pixels nearer a checker line or the quad's outline are skipped.
constexpr double BoundarySlackPixels = 0.1;

struct Outcome {
    int judged = 0, skipped = 0, wrong = 0;
};

Outcome drawAndCompare(Interpolation mode, const TiltedQuad& q, const mat4& clipFromEye,
                       const char* dumpName) {
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::None).value());
    fb.clearColor(vec4(0, 0, 1, 1));  // blue where the quad is not
    std::vector<vec4> pos, uv;
    for (const auto& [u, v] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}) {
        const dvec3 p = q.origin + q.du * u + q.dv * v;
        pos.push_back(clipFromEye * vec4(float(p.x), float(p.y), float(p.z), 1.0f));
        uv.push_back(vec4(float(u), float(v), 0, 0));
    }
    const uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
    ClipSpaceProgram prog;
    prog.varyingCount = 2;
    prog.interpolation = mode;
    prog.shade = [](const FragmentQuad& fq, int lane) {
        const int c = checker(fq.varying(0, lane), fq.varying(1, lane));
        return c == 1 ? vec4(1, 1, 1, 1) : vec4(0, 0, 0, 1);
    };
    DrawCall dc;
    dc.count = 6;
    dc.indexType = IndexType::UInt32;
    dc.indices = idx;
    Renderer r;
    EXPECT_TRUE(r.draw(fb, harness::fullViewport(fb), prog, harness::makeAttribs(pos, &uv), dc).ok());
    harness::dumpImage(dumpName, fb);

    Outcome out;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            auto classify = [&](double px, double py) {
                double u, v;
                return q.uvAt(clipFromEye, px, py, u, v) ? checker(u, v) : -1;
            };
            const int want = classify(x + 0.5, y + 0.5);
            bool clear = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    clear = clear && classify(x + 0.5 + dx * BoundarySlackPixels,
                                              y + 0.5 + dy * BoundarySlackPixels) == want;
            if (!clear) {
                out.skipped += want >= 0 ? 1 : 0;
                continue;
            }
            const uint8_t* c = fb.color(x, y);
            const int got = c[2] == 255 && c[0] == 0 ? -1 : (c[0] == 255 ? 1 : 0);
            if (want >= 0) ++out.judged;
            if (got != want) ++out.wrong;
        }
    return out;
}

// A quad turned about y and tilted steeply away from the eye: its far end is 10x farther than
// its near end, so linear and perspective interpolation differ by many checker cells.
const TiltedQuad Quad{dvec3(-2.2, -1.4, -1.6), dvec3(3.6, 0.2, -1.3), dvec3(1.5, 0.9, -14.0)};

TEST(Perspective, CheckerboardMatchesRayPlaneIntersection) {
    const mat4 clipFromEye = perspectiveDegrees(60.0f, float(W) / H, 0.1f, 100.0f);
    const Outcome o = drawAndCompare(Interpolation::Smooth, Quad, clipFromEye, "perspective_checker");
    EXPECT_EQ(o.wrong, 0) << "of " << o.judged << " judged pixels";
    EXPECT_GT(o.judged, 5000) << "the quad must cover a good part of the screen";
    EXPECT_LT(o.skipped, o.judged / 4) << "too many pixels near boundaries to judge";
}

TEST(Perspective, NoperspectiveInterpolationDoesNotMatch) {
    // The same comparison with screen-linear (u, v): it must fail on a large share of the
    // quad, or the test above could not tell perspective correction from its absence.
    const mat4 clipFromEye = perspectiveDegrees(60.0f, float(W) / H, 0.1f, 100.0f);
    const Outcome o = drawAndCompare(Interpolation::NoPerspective, Quad, clipFromEye,
                                     "perspective_checker_noperspective");
    EXPECT_GT(o.wrong, o.judged / 5);
}

TEST(Perspective, OrthographicNoperspectiveEqualsSmooth) {
    // With w = 1 everywhere the two modes agree: perspective correction divides by w only.
    Framebuffer a = std::move(Framebuffer::create(64, 64, DepthFormat::None).value());
    Framebuffer b = std::move(Framebuffer::create(64, 64, DepthFormat::None).value());
    const std::vector<vec4> pos = {vec4(-0.9f, -0.8f, 0, 1), vec4(0.95f, -0.3f, 0, 1), vec4(-0.2f, 0.9f, 0, 1)};
    const std::vector<vec4> uv = {vec4(0, 0, 0, 0), vec4(1, 0, 0, 0), vec4(0.3f, 1, 0, 0)};
    Renderer r;
    for (Framebuffer* fb : {&a, &b}) {
        ClipSpaceProgram prog;
        prog.varyingCount = 2;
        prog.interpolation = fb == &a ? Interpolation::Smooth : Interpolation::NoPerspective;
        prog.shade = [](const FragmentQuad& fq, int lane) {
            return vec4(fq.varying(0, lane), fq.varying(1, lane), 0, 1);
        };
        fb->clearColor(vec4(0, 0, 0, 0));
        DrawCall dc;
        dc.count = 3;
        ASSERT_TRUE(r.draw(*fb, harness::fullViewport(*fb), prog, harness::makeAttribs(pos, &uv), dc).ok());
    }
    EXPECT_TRUE(a.readColor() == b.readColor());
}

}  // namespace
}  // namespace sgl
