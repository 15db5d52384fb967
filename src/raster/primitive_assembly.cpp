// SPDX-License-Identifier: MIT
#include "raster/primitive_assembly.h"

namespace sgl {

int verticesPerPrimitive(Topology t) {
    switch (t) {
        case Topology::Points: return 1;
        case Topology::Lines:
        case Topology::LineStrip:
        case Topology::LineLoop: return 2;
        case Topology::Triangles:
        case Topology::TriangleStrip:
        case Topology::TriangleFan:
        case Topology::Quads:
        case Topology::QuadStrip:
        case Topology::Polygon: return 3;
    }
    return 3;
}

uint64_t primitiveCount(Topology t, uint64_t n) {
    switch (t) {
        case Topology::Points: return n;
        case Topology::Lines: return n / 2;
        case Topology::LineStrip: return n >= 1 ? n - 1 : 0;
        case Topology::LineLoop: return n >= 2 ? n : 0;
        case Topology::Triangles: return n / 3;
        case Topology::TriangleStrip:
        case Topology::TriangleFan: return n >= 2 ? n - 2 : 0;
        // Counted as the triangles they are split into.
        case Topology::Quads: return n / 4 * 2;
        case Topology::QuadStrip: return n >= 4 ? (n / 2 - 1) * 2 : 0;
        case Topology::Polygon: return n >= 3 ? n - 2 : 0;
    }
    return 0;
}

void assemblePrimitives(Topology topology, ProvokingVertex provoking,
                        const std::vector<uint32_t>& s, std::vector<AssembledPrimitive>& out) {
    out.clear();
    const size_t n = s.size();
    const bool last = provoking == ProvokingVertex::Last;
    auto tri = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t pv, uint8_t edges = 7) {
        out.push_back({{a, b, c}, pv, edges});
    };
    auto line = [&](uint32_t a, uint32_t b) { out.push_back({{a, b, 0}, last ? b : a}); };
    switch (topology) {
        case Topology::Points:
            out.reserve(n);
            for (size_t i = 0; i < n; ++i) out.push_back({{s[i], 0, 0}, s[i]});
            break;
        case Topology::Lines:
            out.reserve(n / 2);
            for (size_t i = 0; i + 1 < n; i += 2)
                out.push_back(assembledLine(s.data(), i / 2, last));
            break;
        case Topology::LineStrip:
            for (size_t i = 0; i + 1 < n; ++i) line(s[i], s[i + 1]);
            break;
        case Topology::LineLoop:
            if (n < 2) break;
            for (size_t i = 0; i + 1 < n; ++i) line(s[i], s[i + 1]);
            line(s[n - 1], s[0]);
            break;
        case Topology::Triangles:
            out.reserve(n / 3);
            for (size_t i = 0; i + 3 <= n; i += 3)
                out.push_back(assembledTriangle(s.data(), i / 3, last));
            break;
        case Topology::TriangleStrip:
            // Odd triangles swap their first two vertices so that all keep one winding;
            // the provoking vertex is i+2 (last) or i (first), table 13.2 of GL 4.6.
            for (size_t i = 0; i + 2 < n; ++i) {
                if (i % 2 == 0)
                    tri(s[i], s[i + 1], s[i + 2], last ? s[i + 2] : s[i]);
                else
                    tri(s[i + 1], s[i], s[i + 2], last ? s[i + 2] : s[i]);
            }
            break;
        case Topology::TriangleFan:
            // Provoking vertex i+2 (last) or i+1 (first): never the hub (GL 4.6 table 13.2).
            for (size_t i = 1; i + 1 < n; ++i)
                tri(s[0], s[i], s[i + 1], last ? s[i + 1] : s[i]);
            break;
        // The splits below are llvmpipe's (measured: tests/mesa ClassicPolygons), so that the
        // interpolation of a colour-non-planar quad matches Mesa's: quad a b c d becomes
        // (a b c) and (a c d), a polygon's triangles are (v[i+1] v[i+2] v0). GL's flat-shading
        // rule (GL 1.5 table 2.2) takes the last vertex of a quad and the first of a polygon,
        // whatever `provoking` says. Bits 0, 1, 2 mark the edges v0v1, v1v2, v2v0 of each
        // triangle that are edges of the quad or polygon.
        case Topology::Quads:
            for (size_t i = 0; i + 3 < n; i += 4) {
                tri(s[i], s[i + 1], s[i + 2], s[i + 3], 0b011);
                tri(s[i], s[i + 2], s[i + 3], s[i + 3], 0b110);
            }
            break;
        case Topology::QuadStrip:
            // Quad k is (a b c d) = v(2k) v(2k+1) v(2k+3) v(2k+2); provoking c = v(2k+3).
            for (size_t i = 0; i + 3 < n; i += 2) {
                tri(s[i], s[i + 1], s[i + 3], s[i + 3], 0b011);
                tri(s[i + 2], s[i], s[i + 3], s[i + 3], 0b101);
            }
            break;
        case Topology::Polygon:
            for (size_t i = 0; i + 2 < n; ++i) {
                const uint8_t edges = uint8_t(1u | (i + 3 == n ? 2u : 0u) | (i == 0 ? 4u : 0u));
                tri(s[i + 1], s[i + 2], s[0], s[0], edges);
            }
            break;
    }
}

}  // namespace sgl
