// SPDX-License-Identifier: MIT
// The test oracle: a slow reference rasterizer written from the rules in words
// (docs/ARCHITECTURE.md: 1/256 snapping with ties to even, the left/bottom fill rule, depth as
// sum(lambda_i z_i)), independent of src/raster's setup, clipper and tile rasterizer: it shares
// only math/ types, the depth keys of raster/depth_format.h and the enums of raster/state.h.
// Every pixel is decided by a plain loop over the bounding box with exact integer edge
// functions, so it can be checked by hand; clip-space input goes through its own
// Sutherland-Hodgman clipper, or, for huge coordinates, a per-pixel ray cast. Below it, in
// namespace sgl::harness, are the helpers the tests use to drive the real pipeline.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "math/vec.h"
#include "raster/depth_format.h"
#include "raster/framebuffer.h"
#include "raster/pipeline.h"
#include "raster/state.h"
#include "shader/shader.h"

namespace sgl::ref {

/// Sub-pixel grid of the reference: 1/256 pixel, the precision the pipeline promises.
constexpr int64_t SubPixels = 256;

/// A vertex in window coordinates: x, y in pixels (origin bottom-left, y up, pixel (i, j) has its
/// centre at (i + 0.5, j + 0.5)); z is window depth (0 near, 1 far).
struct WinVertex {
    double x = 0, y = 0, z = 0;
};

/// One covered pixel and its window depth (not clamped).
struct Fragment {
    int x = 0, y = 0;
    double z = 0;
};

/// Pixels [x0, x1) x [y0, y1) that fragments may land on (framebuffer, viewport, scissor).
struct Bounds {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Rounds a window coordinate (pixels) to the nearest 1/256 pixel (ties to even), in 1/256
/// units.
int64_t snap(double pixels);

/// The fill rule for an edge of a counter-clockwise (y-up) triangle that runs (dx, dy): true
/// when pixel centres exactly on the edge belong to this triangle ("left" and "bottom" edges).
bool edgeOwnsCentres(int64_t dx, int64_t dy);

/// Covered pixels of a triangle in window coordinates, row by row, within `bounds`. The
/// triangle is snapped to 1/256 pixel first; zero snapped area gives no pixels; either winding
/// is accepted. Depth is sum(lambda_i z_i) with lambda_i = E_i / area2 (barycentrics of the
/// snapped triangle at the pixel centre).
std::vector<Fragment> rasterTriangle(const WinVertex (&v)[3], const Bounds& bounds);

/// Signed twice-area of the snapped triangle, 1/256 units squared (> 0 counter-clockwise).
int64_t snappedArea2(const WinVertex (&v)[3]);

/// Distance in pixels from (px, py) to the nearest edge of a closed polygon (window coords).
double distanceToOutline(const std::vector<WinVertex>& polygon, double px, double py);

/// Clip-space side of the reference. Viewport as GL defines it (§13.8.1); depth range near/far.
struct ViewTransform {
    Viewport viewport;
    ClipDepth clipDepth = ClipDepth::NegativeOneToOne;
};

/// Window coordinates of a clip-space point with w > 0: divide, then the viewport mapping.
WinVertex toWindow(const dvec4& clip, const ViewTransform& view);

/// Clips a clip-space polygon (Sutherland-Hodgman, in double) against near, far, w > 0 and
/// |x|, |y| <= guard * w. `guard` (NDC units) only has to keep the polygon's window coordinates
/// finite and small; anything clipped by it lies outside the viewport. Returns the polygon in
/// the same winding, empty when nothing is left.
std::vector<dvec4> clipPolygon(const std::vector<dvec4>& polygon, ClipDepth clipDepth,
                               double guard = 4.0);

/// A plane z = a x + b y + c over window coordinates (pixels).
struct DepthPlane {
    double a = 0, b = 0, c = 0;
    double at(double x, double y) const { return a * x + b * y + c; }
    /// |grad z|, window depth per pixel.
    double slope() const;
};

/// The plane through a polygon's (unsnapped) window vertices, fitted to its largest-area
/// vertex triple. For a clipped triangle that is the exact depth plane of the original
/// triangle: z_ndc is affine in screen space for any planar primitive.
DepthPlane depthPlaneOf(const std::vector<WinVertex>& polygon);

/// The reference for a clip-space triangle: clip, divide, fan-triangulate, rasterTriangle each
/// piece. `outline` (optional) receives the clipped polygon in window coordinates, for
/// tolerance tests near its edges.
std::vector<Fragment> rasterClipTriangle(const dvec4 (&v)[3], const ViewTransform& view,
                                         const Bounds& bounds,
                                         std::vector<WinVertex>* outline = nullptr);

/// Depth tolerance of key comparisons: the pipeline and the reference both compute
/// sum(lambda_i z_i) in double, but the pipeline multiplies by a precomputed 1 / area2 where
/// the reference divides, and sums in its own vertex order. Those differ by a few ulps
/// (< 1e-15 for z in [0, 1]), which changes a stored key only where the depth lies that close
/// to a rounding boundary of the format (not rare on structured scenes, whose depths are often
/// exact ties). A key matches when it is the rounding of some depth within KeySlack of the
/// reference: 1000x the expected error and still 60000x below a D24 step.
constexpr double KeySlack = 1e-12;
bool depthKeyMatches(DepthFormat f, uint32_t key, double zRef);

/// The clip-space triangle seen through one window point (x, y), pixels: the point of the
/// triangle on that pixel's line of sight, found without clipping or dividing vertices. The
/// line of sight is every clip point with x = xn w, y = yn w; on the triangle's plane that
/// fixes the barycentrics up to scale as the null vector of a 2 x 3 system (a cross product of
/// two rows). The point is seen when the barycentrics have one sign, w > 0, and z lies in the
/// depth range. Clipping a polygon interpolates between its vertices, which loses everything
/// when two vertices are 1e30 and the screen is near 0; this never forms such points, so it is
/// the reference for huge coordinates. Returns false when nothing is seen; else `z` is the
/// window depth.
bool castClipTriangle(const dvec4 (&v)[3], const ViewTransform& view, double x, double y,
                      double& z);

/// GL's depth comparison `fragment OP stored` on stored keys, written from the GL table.
bool depthPasses(CompareFunc f, uint32_t fragmentKey, uint32_t storedKey);

/// A reference render target: one 32-bit value per pixel (what the test calls its colour) and
/// a depth key per pixel, row 0 at the bottom.
class Target {
public:
    Target(int width, int height, DepthFormat format);

    int width() const { return width_; }
    int height() const { return height_; }
    void clear(uint32_t value, double depth);
    /// Writes `value` to every fragment passing the depth test (when `depthTest`); depth is
    /// written when the test passes and `depthWrite`.
    void draw(const std::vector<Fragment>& fragments, uint32_t value, bool depthTest,
              CompareFunc func, bool depthWrite);
    uint32_t value(int x, int y) const { return value_[index(x, y)]; }
    uint32_t depthKey(int x, int y) const { return depth_[index(x, y)]; }
    /// The unquantised depth whose key is stored (the clear depth until a fragment writes).
    double depth(int x, int y) const { return z_[index(x, y)]; }

private:
    size_t index(int x, int y) const { return size_t(y) * size_t(width_) + size_t(x); }
    int width_, height_;
    DepthFormat format_;
    std::vector<uint32_t> value_, depth_;
    std::vector<double> z_;
};

}  // namespace sgl::ref

namespace sgl::harness {

/// A program whose vertex stage copies attribute 0 (a vec4) to gl_Position unchanged, so a
/// test controls clip coordinates exactly, and whose varyings are attribute 1's components.
/// The fragment stage writes `color`, or calls `shade` per covered lane when it is set.
class ClipSpaceProgram final : public Program {
public:
    int varyingCount = 0;  ///< 0..4, taken from attribute 1
    Interpolation interpolation = Interpolation::Smooth;
    vec4 color{1, 1, 1, 1};
    std::function<vec4(const FragmentQuad&, int lane)> shade;

    VaryingLayout layout() const override;
    void vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const override;
    void fragment(FragmentQuad& quad) const override;
};

/// Attribute arrays of vec4 positions (attribute 0) and optional vec4 varyings (attribute 1).
/// The vectors must outlive the draw.
VertexAttribs makeAttribs(const std::vector<vec4>& positions,
                          const std::vector<vec4>* varyings = nullptr);

/// State for a viewport covering the framebuffer.
PipelineState fullViewport(const Framebuffer& fb);

/// NDC position (w = 1) whose window coordinates under `vp` are (x, y) to float precision,
/// and the window coordinates the pipeline will actually compute from it.
vec4 ndcFromWindow(const Viewport& vp, double x, double y, double zWindow);
ref::WinVertex windowOfNdc(const Viewport& vp, const vec4& ndc);

/// Bounds of the framebuffer.
ref::Bounds boundsOf(const Framebuffer& fb);

/// Writes the colour buffer to $SOFTGL_TEST_DUMP/<name>.png when that variable is set, so
/// the images a test renders can be looked at. Does nothing otherwise.
void dumpImage(const std::string& name, const Framebuffer& fb);

/// Like dumpImage for additive hit-count images (red = hits): 0 black, 1 white, more red.
void dumpCounts(const std::string& name, const Framebuffer& fb);

/// Number of pixels with red channel r (the "hit count" of additive tests).
int countRed(const Framebuffer& fb, uint8_t r);

/// Appends every pixel's RGBA bytes and depth key (0 without a depth buffer), row by row from
/// the bottom, to `color` and `depth`: what tests compare between two renderings.
void readPixels(const Framebuffer& fb, std::vector<uint8_t>& color, std::vector<uint32_t>& depth);

/// A draw as the tests that compare two renderings see it.
struct Rendered {
    bool ok = false;  ///< the draw succeeded
    uint64_t fragments = 0;
    std::vector<uint8_t> color;  ///< readPixels of the framebuffer after the draw
    std::vector<uint32_t> depth;
};

/// Runs r.draw, then reads the framebuffer back.
Rendered drawAndRead(Renderer& r, Framebuffer& fb, const PipelineState& st, const Program& program,
                     const VertexAttribs& attribs, const DrawCall& dc);

}  // namespace sgl::harness
