// SPDX-License-Identifier: MIT
#include "reference_raster.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "util/check.h"
#include "util/image.h"

namespace sgl::ref {

int64_t snap(double pixels) {
    // Keeps edge-function products (two differences of snapped values) inside int64.
    CHECK(std::abs(pixels) < 1e8);
    // Round to nearest, ties to even (docs/ARCHITECTURE.md "Snapping"): v * 256 is exact in
    // double, so the only rounding is this one.
    const double v = pixels * double(SubPixels);
    double r = std::floor(v);
    const double frac = v - r;
    if (frac > 0.5 || (frac == 0.5 && std::fmod(r, 2.0) != 0.0)) r += 1.0;
    return int64_t(r);
}

bool edgeOwnsCentres(int64_t dx, int64_t dy) {
    // Counter-clockwise with y up, the inside is to the left of every edge. An edge going down
    // (dy < 0) has the inside on its +x side: a left edge. A horizontal edge going towards +x
    // has the inside above it: a bottom edge. Left and bottom edges own the centres on them
    // (docs/ARCHITECTURE.md "Fill rule", llvmpipe's rule in GL's y-up window coordinates).
    if (dy != 0) return dy < 0;
    return dx > 0;
}

int64_t snappedArea2(const WinVertex (&v)[3]) {
    const int64_t x0 = snap(v[0].x), y0 = snap(v[0].y);
    const int64_t x1 = snap(v[1].x), y1 = snap(v[1].y);
    const int64_t x2 = snap(v[2].x), y2 = snap(v[2].y);
    return (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
}

std::vector<Fragment> rasterTriangle(const WinVertex (&v)[3], const Bounds& bounds) {
    std::vector<Fragment> out;
    int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
        X[i] = snap(v[i].x);
        Y[i] = snap(v[i].y);
    }
    int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area2 == 0) return out;
    // Visit the vertices counter-clockwise so that "inside" is E >= 0 for every edge.
    int order[3] = {0, 1, 2};
    if (area2 < 0) {
        std::swap(order[1], order[2]);
        area2 = -area2;
    }

    // Every pixel whose centre could be inside: the snapped bounding box plus a pixel of margin,
    // limited to `bounds`. The edge tests below decide; the box only saves time.
    const int64_t xMin = std::min({X[0], X[1], X[2]}), xMax = std::max({X[0], X[1], X[2]});
    const int64_t yMin = std::min({Y[0], Y[1], Y[2]}), yMax = std::max({Y[0], Y[1], Y[2]});
    const int64_t px0 = std::max<int64_t>(bounds.x0, int64_t(std::floor(double(xMin) / SubPixels)) - 1);
    const int64_t px1 = std::min<int64_t>(bounds.x1 - 1, int64_t(std::ceil(double(xMax) / SubPixels)) + 1);
    const int64_t py0 = std::max<int64_t>(bounds.y0, int64_t(std::floor(double(yMin) / SubPixels)) - 1);
    const int64_t py1 = std::min<int64_t>(bounds.y1 - 1, int64_t(std::ceil(double(yMax) / SubPixels)) + 1);

    for (int64_t py = py0; py <= py1; ++py) {
        for (int64_t px = px0; px <= px1; ++px) {
            // The pixel centre in 1/256 units.
            const int64_t cx = px * SubPixels + SubPixels / 2;
            const int64_t cy = py * SubPixels + SubPixels / 2;
            bool inside = true;
            int64_t e[3];
            for (int i = 0; i < 3; ++i) {
                // Edge opposite vertex order[i], running a -> b; e > 0 on its inner side and
                // e == area2 at the opposite vertex, so e / area2 is that vertex's barycentric.
                const int a = order[(i + 1) % 3], b = order[(i + 2) % 3];
                const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
                e[i] = dx * (cy - Y[a]) - dy * (cx - X[a]);
                if (e[i] < 0 || (e[i] == 0 && !edgeOwnsCentres(dx, dy))) inside = false;
            }
            if (!inside) continue;
            double z = 0.0;
            for (int i = 0; i < 3; ++i) z += double(e[i]) / double(area2) * v[order[i]].z;
            out.push_back({int(px), int(py), z});
        }
    }
    return out;
}

double distanceToOutline(const std::vector<WinVertex>& polygon, double px, double py) {
    double best = INFINITY;
    const size_t n = polygon.size();
    for (size_t i = 0; i < n; ++i) {
        const WinVertex& a = polygon[i];
        const WinVertex& b = polygon[(i + 1) % n];
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double len2 = dx * dx + dy * dy;
        double t = len2 > 0.0 ? ((px - a.x) * dx + (py - a.y) * dy) / len2 : 0.0;
        t = std::clamp(t, 0.0, 1.0);
        const double ex = a.x + t * dx - px, ey = a.y + t * dy - py;
        best = std::min(best, std::sqrt(ex * ex + ey * ey));
    }
    return best;
}

WinVertex toWindow(const dvec4& clip, const ViewTransform& view) {
    const Viewport& vp = view.viewport;
    const double xd = clip.x / clip.w, yd = clip.y / clip.w, zd = clip.z / clip.w;
    const double n = vp.depthNear, f = vp.depthFar;
    // GL 4.6 §13.8.1: xw = (px / 2) xd + ox with ox = x + px / 2, likewise y; depth by the
    // clip-depth convention.
    WinVertex w;
    w.x = (vp.width * 0.5) * xd + (vp.x + vp.width * 0.5);
    w.y = (vp.height * 0.5) * yd + (vp.y + vp.height * 0.5);
    w.z = view.clipDepth == ClipDepth::NegativeOneToOne ? ((f - n) * 0.5) * zd + (n + f) * 0.5
                                                        : (f - n) * zd + n;
    return w;
}

std::vector<dvec4> clipPolygon(const std::vector<dvec4>& polygon, ClipDepth clipDepth,
                               double guard) {
    // Each plane as a signed distance, inside when >= 0.
    const std::function<double(const dvec4&)> planes[] = {
        [&](const dvec4& p) { return clipDepth == ClipDepth::NegativeOneToOne ? p.z + p.w : p.z; },
        [](const dvec4& p) { return p.w - p.z; },
        [](const dvec4& p) { return p.w - 1e-300; },  // w > 0, so the divide is defined
        [&](const dvec4& p) { return p.x + guard * p.w; },
        [&](const dvec4& p) { return guard * p.w - p.x; },
        [&](const dvec4& p) { return p.y + guard * p.w; },
        [&](const dvec4& p) { return guard * p.w - p.y; },
    };
    std::vector<dvec4> cur = polygon;
    for (const auto& dist : planes) {
        std::vector<dvec4> next;
        const size_t n = cur.size();
        for (size_t i = 0; i < n; ++i) {
            const dvec4& s = cur[i];
            const dvec4& e = cur[(i + 1) % n];
            const double ds = dist(s), de = dist(e);
            const bool sIn = ds >= 0.0, eIn = de >= 0.0;
            if (sIn) next.push_back(s);
            if (sIn != eIn) {
                // From the inside end, so both polygons sharing an edge get the same point.
                const dvec4& in = sIn ? s : e;
                const dvec4& out = sIn ? e : s;
                const double dIn = sIn ? ds : de, dOut = sIn ? de : ds;
                const double t = dIn / (dIn - dOut);
                next.push_back(in + (out - in) * t);
            }
        }
        cur = std::move(next);
        if (cur.size() < 3) return {};
    }
    return cur;
}

double DepthPlane::slope() const { return std::sqrt(a * a + b * b); }

DepthPlane depthPlaneOf(const std::vector<WinVertex>& p) {
    // Largest |area| triple: the best conditioned fit.
    double best = 0.0;
    size_t bi = 0, bj = 1, bk = 2;
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j)
            for (size_t k = j + 1; k < p.size(); ++k) {
                const double area = std::abs((p[j].x - p[i].x) * (p[k].y - p[i].y) -
                                             (p[k].x - p[i].x) * (p[j].y - p[i].y));
                if (area > best) best = area, bi = i, bj = j, bk = k;
            }
    DepthPlane plane;
    if (best == 0.0) return plane;
    // Solve z = a x + b y + c through the three points (Cramer's rule on the differences).
    const WinVertex &o = p[bi], &u = p[bj], &v = p[bk];
    const double ux = u.x - o.x, uy = u.y - o.y, uz = u.z - o.z;
    const double vx = v.x - o.x, vy = v.y - o.y, vz = v.z - o.z;
    const double det = ux * vy - vx * uy;
    plane.a = (uz * vy - vz * uy) / det;
    plane.b = (ux * vz - vx * uz) / det;
    plane.c = o.z - plane.a * o.x - plane.b * o.y;
    return plane;
}

std::vector<Fragment> rasterClipTriangle(const dvec4 (&v)[3], const ViewTransform& view,
                                         const Bounds& bounds, std::vector<WinVertex>* outline) {
    const std::vector<dvec4> poly = clipPolygon({v[0], v[1], v[2]}, view.clipDepth);
    std::vector<WinVertex> w;
    for (const dvec4& p : poly) w.push_back(toWindow(p, view));
    if (outline) *outline = w;
    std::vector<Fragment> out;
    for (size_t i = 1; i + 1 < w.size(); ++i) {
        const WinVertex tri[3] = {w[0], w[i], w[i + 1]};
        const std::vector<Fragment> f = rasterTriangle(tri, bounds);
        out.insert(out.end(), f.begin(), f.end());
    }
    return out;
}

bool castClipTriangle(const dvec4 (&v)[3], const ViewTransform& view, double x, double y,
                      double& z) {
    const Viewport& vp = view.viewport;
    // Window to NDC, inverting GL 4.6 §13.8.1.
    const double xn = (x - (vp.x + vp.width * 0.5)) / (vp.width * 0.5);
    const double yn = (y - (vp.y + vp.height * 0.5)) / (vp.height * 0.5);
    // sum_i l_i (v_i.x - xn v_i.w) = 0 and sum_i l_i (v_i.y - yn v_i.w) = 0.
    const dvec3 r0(v[0].x - xn * v[0].w, v[1].x - xn * v[1].w, v[2].x - xn * v[2].w);
    const dvec3 r1(v[0].y - yn * v[0].w, v[1].y - yn * v[1].w, v[2].y - yn * v[2].w);
    const dvec3 n = cross(r0, r1);
    const bool allPos = n.x >= 0 && n.y >= 0 && n.z >= 0, allNeg = n.x <= 0 && n.y <= 0 && n.z <= 0;
    const double sum = n.x + n.y + n.z;
    if (!(allPos || allNeg) || sum == 0.0 || !std::isfinite(sum)) return false;
    // Barycentrics summing to 1; scale each term separately so nothing overflows.
    const dvec3 l(n.x / sum, n.y / sum, n.z / sum);
    const dvec4 p = v[0] * l.x + v[1] * l.y + v[2] * l.z;
    if (!(p.w > 0.0)) return false;
    const double zMin = view.clipDepth == ClipDepth::NegativeOneToOne ? -p.w : 0.0;
    if (!(p.z >= zMin && p.z <= p.w)) return false;
    z = toWindow(p, view).z;
    return true;
}

bool depthKeyMatches(DepthFormat f, uint32_t key, double zRef) {
    return key >= depthToKey(f, zRef - KeySlack) && key <= depthToKey(f, zRef + KeySlack);
}

bool depthPasses(CompareFunc f, uint32_t fragmentKey, uint32_t storedKey) {
    switch (f) {
        case CompareFunc::Never: return false;
        case CompareFunc::Always: return true;
        case CompareFunc::Less: return fragmentKey < storedKey;
        case CompareFunc::LessEqual: return fragmentKey <= storedKey;
        case CompareFunc::Equal: return fragmentKey == storedKey;
        case CompareFunc::NotEqual: return fragmentKey != storedKey;
        case CompareFunc::Greater: return fragmentKey > storedKey;
        case CompareFunc::GreaterEqual: return fragmentKey >= storedKey;
    }
    return false;
}

Target::Target(int width, int height, DepthFormat format)
    : width_(width), height_(height), format_(format),
      value_(size_t(width) * size_t(height), 0), depth_(size_t(width) * size_t(height), 0),
      z_(size_t(width) * size_t(height), 0.0) {}

void Target::clear(uint32_t value, double depth) {
    std::fill(value_.begin(), value_.end(), value);
    std::fill(depth_.begin(), depth_.end(), depthToKey(format_, depth));
    std::fill(z_.begin(), z_.end(), depth);
}

void Target::draw(const std::vector<Fragment>& fragments, uint32_t value, bool depthTest,
                  CompareFunc func, bool depthWrite) {
    for (const Fragment& f : fragments) {
        const size_t i = index(f.x, f.y);
        if (depthTest) {
            const uint32_t key = depthToKey(format_, f.z);
            if (!depthPasses(func, key, depth_[i])) continue;
            if (depthWrite) {
                depth_[i] = key;
                z_[i] = f.z;
            }
        }
        value_[i] = value;
    }
}

}  // namespace sgl::ref

namespace sgl::harness {

VaryingLayout ClipSpaceProgram::layout() const {
    VaryingLayout l;
    l.count = varyingCount;
    l.set(0, varyingCount, interpolation);
    return l;
}

void ClipSpaceProgram::vertex(const VertexAttribs& in, uint32_t index, VertexOut& out) const {
    out.gl_Position = in.attrib[0].fetch(index);
    const vec4 v = in.attrib[1].fetch(index);
    for (int k = 0; k < varyingCount; ++k) out.varyings[k] = v[k];
}

void ClipSpaceProgram::fragment(FragmentQuad& quad) const {
    for (int i = 0; i < 4; ++i) quad.gl_FragColor[i] = shade && quad.covered(i) ? shade(quad, i) : color;
}

VertexAttribs makeAttribs(const std::vector<vec4>& positions, const std::vector<vec4>* varyings) {
    VertexAttribs a;
    a.vertexCount = uint32_t(positions.size());
    a.attrib[0].data = positions.data();
    a.attrib[0].size = 4;
    if (varyings) {
        CHECK(varyings->size() >= positions.size());
        a.attrib[1].data = varyings->data();
        a.attrib[1].size = 4;
    }
    return a;
}

PipelineState fullViewport(const Framebuffer& fb) {
    PipelineState s;
    s.viewport = Viewport{0, 0, fb.width(), fb.height()};
    return s;
}

vec4 ndcFromWindow(const Viewport& vp, double x, double y, double zWindow) {
    const double hw = vp.width * 0.5, hh = vp.height * 0.5;
    const double n = vp.depthNear, f = vp.depthFar;
    return vec4(float((x - (vp.x + hw)) / hw), float((y - (vp.y + hh)) / hh),
                float((zWindow - (n + f) * 0.5) / ((f - n) * 0.5)), 1.0f);
}

ref::WinVertex windowOfNdc(const Viewport& vp, const vec4& ndc) {
    ref::ViewTransform view;
    view.viewport = vp;
    return ref::toWindow(dvec4(ndc), view);
}

ref::Bounds boundsOf(const Framebuffer& fb) { return {0, 0, fb.width(), fb.height()}; }

void dumpImage(const std::string& name, const Framebuffer& fb) {
    const char* dir = std::getenv("SOFTGL_TEST_DUMP");
    if (!dir || !*dir) return;
    const Status s = writePng(std::string(dir) + "/" + name + ".png", fb.readColor());
    if (!s) std::fprintf(stderr, "dumpImage: %s\n", s.error().toString().c_str());
}

void dumpCounts(const std::string& name, const Framebuffer& fb) {
    const char* dir = std::getenv("SOFTGL_TEST_DUMP");
    if (!dir || !*dir) return;
    Image img = fb.readColor();
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        const uint8_t n = img.rgba[i];
        img.rgba[i] = n > 0 ? 255 : 0;
        img.rgba[i + 1] = img.rgba[i + 2] = n == 1 ? 255 : 0;
        img.rgba[i + 3] = 255;
    }
    const Status s = writePng(std::string(dir) + "/" + name + ".png", img);
    if (!s) std::fprintf(stderr, "dumpCounts: %s\n", s.error().toString().c_str());
}

void readPixels(const Framebuffer& fb, std::vector<uint8_t>& color, std::vector<uint32_t>& depth) {
    const bool hasDepth = fb.depthFormat() != DepthFormat::None;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) {
            const uint8_t* p = fb.color(x, y);
            color.insert(color.end(), p, p + 4);
            depth.push_back(hasDepth ? fb.depthKey(x, y) : 0u);
        }
}

Rendered drawAndRead(Renderer& r, Framebuffer& fb, const PipelineState& st, const Program& program,
                     const VertexAttribs& attribs, const DrawCall& dc) {
    Rendered out;
    const Result<DrawStats> s = r.draw(fb, st, program, attribs, dc);
    out.ok = s.ok();
    if (s.ok()) out.fragments = s->fragments;
    readPixels(fb, out.color, out.depth);
    return out;
}

int countRed(const Framebuffer& fb, uint8_t r) {
    int n = 0;
    for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x) n += fb.color(x, y)[0] == r ? 1 : 0;
    return n;
}

}  // namespace sgl::harness
