// SPDX-License-Identifier: MIT
#include "raster/clipper.h"

#include "raster/vertex_processor.h"

namespace sgl {

namespace {

constexpr int Near = 0, Far = 1, WPlane = 2;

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
    return p;
}

uint32_t ClipPlanes::outcode(const float* pos) const {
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
    // Sutherland-Hodgman against each plane some vertex is outside of.
    for (int p = 0; p < ClipPlanes::Count && n > 0; ++p) {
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
