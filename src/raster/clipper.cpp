// SPDX-License-Identifier: MIT
#include "raster/clipper.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>

#include "raster/vertex_processor.h"

namespace sgl {

namespace {

constexpr int Near = 0, Far = 1, WPlane = ClipPlanes::WPlane;

struct Vertex {
    double pos[4];
    const float* src;  ///< the input vertex when unchanged, else null
    float* made;       ///< arena copy once materialised
};

double distanceTo(const ClipPlanes& p, int i, const double* pos) {
    return p.plane[i][0] * pos[0] + p.plane[i][1] * pos[1] + p.plane[i][2] * pos[2] +
           p.plane[i][3] * pos[3] + p.offset[i];
}

}  // namespace

ClipPlanes ClipPlanes::forViewport(const Viewport& vp, ClipDepth depth) {
    ClipPlanes p{};
    auto set = [&](int i, double x, double y, double z, double w, double o) {
        p.plane[i][0] = x;
        p.plane[i][1] = y;
        p.plane[i][2] = z;
        p.plane[i][3] = w;
        p.offset[i] = o;
    };
    if (depth == ClipDepth::NegativeOneToOne)
        set(Near, 0, 0, 1, 1, 0);  // z >= -w
    else
        set(Near, 0, 0, 1, 0, 0);  // z >= 0
    set(Far, 0, 0, -1, 1, 0);      // z <= w
    set(WPlane, 0, 0, 0, 1, -MinClipW);
    // Guard band: NDC x where window x = vp.x + (xn + 1) * width / 2 reaches +-GuardBandPixels.
    const double hw = vp.width * 0.5, hh = vp.height * 0.5;
    const double xMin = (-GuardBandPixels - vp.x) / hw - 1.0;
    const double xMax = (GuardBandPixels - vp.x) / hw - 1.0;
    const double yMin = (-GuardBandPixels - vp.y) / hh - 1.0;
    const double yMax = (GuardBandPixels - vp.y) / hh - 1.0;
    set(3, 1, 0, 0, -xMin, 0);  // x >= xMin * w
    set(4, -1, 0, 0, xMax, 0);  // x <= xMax * w
    set(5, 0, 1, 0, -yMin, 0);
    set(6, 0, -1, 0, yMax, 0);
    const double pairs[6][2] = {
        {p.plane[Near][2], p.plane[Far][2]}, {p.plane[Near][3], p.plane[Far][3]},
        {p.plane[3][0], p.plane[4][0]},      {p.plane[3][3], p.plane[4][3]},
        {p.plane[5][1], p.plane[6][1]},      {p.plane[5][3], p.plane[6][3]}};
    std::memcpy(p.pairs, pairs, sizeof pairs);
    return p;
}

uint32_t ClipPlanes::outcodeFull(const float* pos) const {
    const double d[4] = {pos[0], pos[1], pos[2], pos[3]};
    uint32_t code = 0;
    for (int i = 0; i < Count; ++i)
        if (!(distanceTo(*this, i, d) >= 0.0)) code |= 1u << i;  // NaN counts as outside
    return code;
}

namespace {

// A vertex on segment (in, out) where it crosses plane i. Always computed from the inside
// end towards the outside end, so two triangles sharing the edge create the same vertex.
Vertex intersect(const ClipPlanes& planes, int i, const Vertex& in, const Vertex& out,
                 int varyings, Arena& arena) {
    const double dIn = distanceTo(planes, i, in.pos), dOut = distanceTo(planes, i, out.pos);
    const double t = dIn / (dIn - dOut);  // dIn >= 0 > dOut, so t in [0, 1)
    Vertex v;
    for (int k = 0; k < 4; ++k) v.pos[k] = in.pos[k] + t * (out.pos[k] - in.pos[k]);
    v.src = nullptr;
    const int stride = ShadedVertices::VaryingOffset + varyings;
    v.made = arena.alloc<float>(size_t(stride));
    const float* a = in.src ? in.src : in.made;
    const float* b = out.src ? out.src : out.made;
    for (int k = 0; k < 4; ++k) v.made[k] = float(v.pos[k]);
    for (int k = 4; k < stride; ++k) v.made[k] = float(a[k] + t * (double(b[k]) - a[k]));
    return v;
}

// --- Guard-band clipping in 2D homogeneous (x, y, w) space -------------------------------
// The x/y planes do not involve z, so they act on the triangle's projection to (x, y, w), a
// convex cone {sum b_i h_i : b_i >= 0}. Every vertex the clip makes is the intersection of
// two known lines of that space: a triangle edge, h_j x h_k (exact to one rounding: float
// inputs make exact double products), or a clip plane. Computing it as a cross product of
// the two lines keeps its relative precision whatever the size of the input coordinates
// (A + t (B - A) between two ends at 1e30 has an absolute error of 1e14, far more than the
// guard band). A new vertex on a triangle edge is computed from that edge alone, with its
// ends in a canonical order, so the two triangles sharing the edge make it bit-identical.

using Vec3d = std::array<double, 3>;

// a * d - b * c to within about one rounding (Kahan's algorithm with fma).
double det2(double a, double b, double c, double d) {
    const double w = b * c;
    const double e = std::fma(-b, c, w);
    const double f = std::fma(a, d, -w);
    return f + e;
}
Vec3d cross(const Vec3d& u, const Vec3d& v) {
    return {det2(u[1], u[2], v[1], v[2]), det2(u[2], u[0], v[2], v[0]),
            det2(u[0], u[1], v[0], v[1])};
}
double dot3(const Vec3d& u, const Vec3d& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
double maxAbs(const Vec3d& u) {
    return std::max({std::abs(u[0]), std::abs(u[1]), std::abs(u[2])});
}
Vec3d scaled(const Vec3d& u, double s) { return {u[0] * s, u[1] * s, u[2] * s}; }
Vec3d xyw(const float* v) { return {double(v[0]), double(v[1]), double(v[3])}; }

// Whether the position of a sorts before that of b (a canonical order for edge ends).
bool positionBefore(const float* a, const float* b) {
    for (int k = 0; k < 4; ++k) {
        const uint32_t x = std::bit_cast<uint32_t>(a[k]), y = std::bit_cast<uint32_t>(b[k]);
        if (x != y) return x < y;
    }
    return false;
}

struct ConeVertex {
    Vec3d p;       ///< a ray of the cone, scaled to max |component| = 1
    int orig;      ///< 0..2: an input vertex; -1: made by clipping
    int edge;      ///< made on triangle edge `edge` (0..2, see ConeEdge); -1: interior
};
struct ConeEdge {  ///< the line the polygon edge from vertex i to i + 1 lies on
    Vec3d line;
    int edge;      ///< triangle edge index, or -1 for a clip plane
};

// Clips triangle `in` against the guard-band planes set in `outcode` and writes the result,
// as full clip-space vertices, to `outv`. Returns the vertex count (0: nothing left).
int clipGuardBand(const ClipPlanes& planes, const float* const (&in)[3], uint32_t outcode,
                  int varyings, Arena& arena, Vertex* outv) {
    const Vec3d h[3] = {xyw(in[0]), xyw(in[1]), xyw(in[2])};
    // Triangle edge e runs between in[e] and in[(e + 1) % 3]; its ends in canonical order.
    int lo[3], hi[3];
    Vec3d edgeLine[3];
    for (int e = 0; e < 3; ++e) {
        const int j = e, k = (e + 1) % 3;
        const bool swap = positionBefore(in[k], in[j]);
        lo[e] = swap ? k : j;
        hi[e] = swap ? j : k;
        edgeLine[e] = cross(h[lo[e]], h[hi[e]]);
    }
    // Barycentric lines: b_i(P) = L_i . P / det for interior vertices.
    const Vec3d bary[3] = {cross(h[1], h[2]), cross(h[2], h[0]), cross(h[0], h[1])};
    const double det = dot3(bary[0], h[0]);
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return 0;  // edge-on: no area

    ConeVertex bufA[MaxClippedVertices], bufB[MaxClippedVertices];
    ConeEdge edgesA[MaxClippedVertices], edgesB[MaxClippedVertices];
    ConeVertex* cur = bufA;
    ConeVertex* next = bufB;
    ConeEdge* curE = edgesA;
    ConeEdge* nextE = edgesB;
    int n = 3;
    for (int i = 0; i < 3; ++i) {
        cur[i] = {scaled(h[i], 1.0 / maxAbs(h[i])), i, -1};
        curE[i] = {edgeLine[i], i};
    }
    for (int p = 3; p < ClipPlanes::Count && n > 0; ++p) {
        if (!(outcode & (1u << p))) continue;
        const Vec3d l = {planes.plane[p][0], planes.plane[p][1], planes.plane[p][3]};
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const ConeVertex& s = cur[i];
            const ConeVertex& e = cur[(i + 1) % n];
            const bool sIn = dot3(l, s.p) >= 0.0, eIn = dot3(l, e.p) >= 0.0;
            if (sIn) {
                next[m] = s;
                nextE[m++] = curE[i];
            }
            if (sIn != eIn && m < MaxClippedVertices) {
                // The crossing: the edge's line meets the plane's; pick the ray between s and e.
                Vec3d x = cross(curE[i].line, l);
                const double sx = maxAbs(x);
                if (!(sx > 0.0) || !std::isfinite(sx)) continue;  // parallel: touches only
                x = scaled(x, 1.0 / sx);
                // Right sign: x = a s + b e with a, b >= 0. With n = s ^ e, a has the sign of
                // (x ^ e) . n and b that of (s ^ x) . n; their sum stays decisive when x
                // coincides with s or e (one of them is 0) and is symmetric in s and e.
                const Vec3d nse = cross(s.p, e.p);
                if (dot3(cross(x, e.p), nse) + dot3(cross(s.p, x), nse) < 0.0)
                    x = scaled(x, -1.0);
                next[m] = {x, -1, curE[i].edge};
                // Leaving (s in, e out): the polygon continues along the plane; entering: along
                // the edge.
                nextE[m++] = sIn ? ConeEdge{l, -1} : curE[i];
            }
        }
        n = m;
        std::swap(cur, next);
        std::swap(curE, nextE);
    }
    if (n < 3) return 0;

    const int stride = ShadedVertices::VaryingOffset + varyings;
    for (int i = 0; i < n; ++i) {
        const ConeVertex& v = cur[i];
        Vertex& o = outv[i];
        if (v.orig >= 0) {
            for (int k = 0; k < 4; ++k) o.pos[k] = in[v.orig][k];
            o.src = in[v.orig];
            o.made = nullptr;
            continue;
        }
        // Weights of the input vertices: on edge e from that edge's ends only, else from the
        // barycentric lines. The point is sum(weight_i V_i) / sum(weight_i), and its (x, y, w)
        // is P * (its scale), taken from P itself to keep P's precision.
        double wgt[3] = {0.0, 0.0, 0.0};
        double pScale;
        if (v.edge >= 0) {
            const int j = lo[v.edge], k = hi[v.edge];
            const double mj = maxAbs(h[j]), mk = maxAbs(h[k]);
            const Vec3d hj = scaled(h[j], 1.0 / mj), hk = scaled(h[k], 1.0 / mk);
            // P = (a hj + b hk) / |L|^2 with L = hj x hk, a = (P x hk).L, b = (hj x P).L.
            const Vec3d L = cross(hj, hk);
            const double a = dot3(cross(v.p, hk), L), b = dot3(cross(hj, v.p), L);
            const double ll = dot3(L, L);
            if (!(a >= 0.0 && b >= 0.0 && a + b > 0.0 && ll > 0.0)) return 0;
            wgt[j] = a / mj;
            wgt[k] = b / mk;
            pScale = ll / (wgt[j] + wgt[k]);
        } else {
            double sum = 0.0;
            for (int t = 0; t < 3; ++t) {
                wgt[t] = dot3(bary[t], v.p) / det;
                sum += wgt[t];
            }
            if (!(sum > 0.0)) return 0;
            pScale = 1.0 / sum;
        }
        const double wsum = wgt[0] + wgt[1] + wgt[2];
        double beta[3];
        for (int t = 0; t < 3; ++t) beta[t] = wgt[t] / wsum;
        o.pos[0] = v.p[0] * pScale;
        o.pos[1] = v.p[1] * pScale;
        o.pos[3] = v.p[2] * pScale;
        o.pos[2] = beta[0] * double(in[0][2]) + beta[1] * double(in[1][2]) +
                   beta[2] * double(in[2][2]);
        o.src = nullptr;
        o.made = arena.alloc<float>(size_t(stride));
        for (int k = 0; k < 4; ++k) o.made[k] = float(o.pos[k]);
        for (int k = 4; k < stride; ++k)
            o.made[k] = float(beta[0] * in[0][k] + beta[1] * in[1][k] + beta[2] * in[2][k]);
    }
    return n;
}

}  // namespace

void clipTriangle(const ClipPlanes& planes, const float* a, const float* b, const float* c,
                  uint32_t outcodeOr, int varyings, Arena& arena, ClippedPolygon& out) {
    Vertex bufA[MaxClippedVertices], bufB[MaxClippedVertices];
    Vertex* cur = bufA;
    Vertex* next = bufB;
    int n = 3;
    const float* in[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) {
        for (int k = 0; k < 4; ++k) cur[i].pos[k] = in[i][k];
        cur[i].src = in[i];
        cur[i].made = nullptr;
    }
    // The guard band first, in (x, y, w) space (above), so that near and far then see only
    // vertices of moderate size.
    constexpr uint32_t GuardPlanes = 0x78;  // planes 3..6
    if (outcodeOr & GuardPlanes) {
        n = clipGuardBand(planes, in, outcodeOr, varyings, arena, cur);
        if (n < 3) {
            out.count = 0;
            return;
        }
    }
    // Sutherland-Hodgman against near, far and w, where some vertex is outside.
    for (int p = 0; p < 3 && n > 0; ++p) {
        if (!(outcodeOr & (1u << p))) continue;
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const Vertex& s = cur[i];
            const Vertex& e = cur[(i + 1) % n];
            const bool sIn = distanceTo(planes, p, s.pos) >= 0.0;
            const bool eIn = distanceTo(planes, p, e.pos) >= 0.0;
            if (sIn) next[m++] = s;
            if (sIn != eIn && m < MaxClippedVertices)
                next[m++] = sIn ? intersect(planes, p, s, e, varyings, arena)
                                : intersect(planes, p, e, s, varyings, arena);
        }
        n = m;
        std::swap(cur, next);
    }
    out.count = n >= 3 ? n : 0;
    for (int i = 0; i < out.count; ++i) out.v[i] = cur[i].src ? cur[i].src : cur[i].made;
}

bool clipLine(const ClipPlanes& planes, const float* a, const float* b, int varyings,
              Arena& arena, const float*& out0, const float*& out1) {
    // Liang-Barsky: keep the parameter interval [t0, t1] of a + t (b - a) inside all planes.
    // Each bound is also kept as s = 1 - t, computed directly, and a new end is interpolated
    // from the nearer end of the segment (as clipTriangle interpolates from the inside end):
    // with a = 1e38 and b near the plane, t rounds to 1 and a + t (b - a) cancels to w = 0,
    // while b + s (a - b) keeps the precision of b.
    const double pa[4] = {a[0], a[1], a[2], a[3]}, pb[4] = {b[0], b[1], b[2], b[3]};
    double t0 = 0.0, s0 = 1.0, t1 = 1.0, s1 = 0.0;
    for (int p = 0; p < ClipPlanes::Count; ++p) {
        const double da = distanceTo(planes, p, pa), db = distanceTo(planes, p, pb);
        if (!(da >= 0.0) && !(db >= 0.0)) return false;
        if (da >= 0.0 && db >= 0.0) continue;
        const double t = da / (da - db), s = db / (db - da);
        if (da < 0.0) {
            t0 = std::max(t0, t);
            s0 = std::min(s0, s);
        } else {
            t1 = std::min(t1, t);
            s1 = std::max(s1, s);
        }
        if (t0 > t1 || s0 < s1) return false;
    }
    const int stride = ShadedVertices::VaryingOffset + varyings;
    auto make = [&](double t, double s) {
        float* v = arena.alloc<float>(size_t(stride));
        for (int k = 0; k < stride; ++k)
            v[k] = float(t <= 0.5 ? a[k] + t * (double(b[k]) - a[k]) : b[k] + s * (double(a[k]) - b[k]));
        return static_cast<const float*>(v);
    };
    out0 = t0 > 0.0 ? make(t0, s0) : a;
    out1 = t1 < 1.0 ? make(t1, s1) : b;
    return true;
}

bool pointInside(const float* pos, ClipDepth depth) {
    const double x = pos[0], y = pos[1], z = pos[2], w = pos[3];
    if (!(w >= MinClipW)) return false;
    const double zMin = depth == ClipDepth::NegativeOneToOne ? -w : 0.0;
    return x >= -w && x <= w && y >= -w && y <= w && z >= zMin && z <= w;
}

}  // namespace sgl
