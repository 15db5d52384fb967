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
        case Topology::TriangleFan: return 3;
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
    }
    return 0;
}

void assemblePrimitives(Topology topology, ProvokingVertex provoking,
                        const std::vector<uint32_t>& s, std::vector<AssembledPrimitive>& out) {
    out.clear();
    const size_t n = s.size();
    const bool last = provoking == ProvokingVertex::Last;
    auto tri = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t pv) {
        out.push_back({{a, b, c}, pv});
    };
    auto line = [&](uint32_t a, uint32_t b) { out.push_back({{a, b, 0}, last ? b : a}); };
    switch (topology) {
        case Topology::Points:
            out.reserve(n);
            for (size_t i = 0; i < n; ++i) out.push_back({{s[i], 0, 0}, s[i]});
            break;
        case Topology::Lines:
            for (size_t i = 0; i + 1 < n; i += 2) line(s[i], s[i + 1]);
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
            for (size_t i = 0; i + 2 < n; i += 3)
                tri(s[i], s[i + 1], s[i + 2], last ? s[i + 2] : s[i]);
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
    }
}

}  // namespace sgl
