// SPDX-License-Identifier: MIT
#include "scene/mesh.h"

#include <algorithm>
#include <unordered_set>

#include "util/string_printf.h"

namespace sgl {

std::span<const uint32_t> Mesh::face(int f) const {
    DCHECK_GE(f, 0);
    DCHECK_LT(f, faceCount());
    return std::span<const uint32_t>(faceIndices)
        .subspan(faceStarts[f], faceStarts[f + 1] - faceStarts[f]);
}

int Mesh::faceSize(int f) const { return int(faceStarts[f + 1] - faceStarts[f]); }

void Mesh::addFace(std::span<const uint32_t> corners) {
    if (faceStarts.empty()) faceStarts.push_back(0);
    faceIndices.insert(faceIndices.end(), corners.begin(), corners.end());
    faceStarts.push_back(uint32_t(faceIndices.size()));
}

void Mesh::addFace(std::initializer_list<uint32_t> corners) {
    addFace(std::span<const uint32_t>(corners.begin(), corners.size()));
}

void Mesh::clearFaces() {
    faceIndices.clear();
    faceStarts.assign(1, 0);
}

bool Mesh::isTriangleMesh() const {
    for (int f = 0; f < faceCount(); ++f)
        if (faceSize(f) != 3) return false;
    return true;
}

int Mesh::triangleCount() const {
    int n = 0;
    for (int f = 0; f < faceCount(); ++f) n += std::max(0, faceSize(f) - 2);
    return n;
}

std::vector<uint32_t> Mesh::triangleIndices() const {
    std::vector<uint32_t> tris;
    tris.reserve(size_t(triangleCount()) * 3);
    for (int f = 0; f < faceCount(); ++f) {
        std::span<const uint32_t> c = face(f);
        for (size_t i = 1; i + 1 < c.size(); ++i) {
            tris.push_back(c[0]);
            tris.push_back(c[i]);
            tris.push_back(c[i + 1]);
        }
    }
    return tris;
}

std::vector<uint32_t> Mesh::edgeIndices() const {
    std::vector<uint32_t> lines;
    std::unordered_set<uint64_t> seen;
    for (int f = 0; f < faceCount(); ++f) {
        std::span<const uint32_t> c = face(f);
        for (size_t i = 0; i < c.size(); ++i) {
            uint32_t a = c[i], b = c[(i + 1) % c.size()];
            if (a > b) std::swap(a, b);
            if (!seen.insert((uint64_t(a) << 32) | b).second) continue;
            lines.push_back(a);
            lines.push_back(b);
        }
    }
    return lines;
}

Status Mesh::validate() const {
    size_t n = positions.size();
    if (!normals.empty() && normals.size() != n)
        return Error(stringPrintf("mesh has %zu normals for %zu positions", normals.size(), n));
    if (!colors.empty() && colors.size() != n)
        return Error(stringPrintf("mesh has %zu colours for %zu positions", colors.size(), n));
    if (faceStarts.empty() || faceStarts.front() != 0 || faceStarts.back() != faceIndices.size())
        return Error("mesh faceStarts does not match faceIndices");
    for (int f = 0; f < faceCount(); ++f) {
        if (faceStarts[f + 1] < faceStarts[f])
            return Error(stringPrintf("mesh faceStarts decreases at face %d", f));
        if (faceSize(f) < 3)
            return Error(
                stringPrintf("face %d has %d corners (at least 3 needed)", f, faceSize(f)));
        for (uint32_t v : face(f))
            if (v >= n)
                return Error(stringPrintf("face %d uses vertex %u, but the mesh has %zu", f, v, n));
    }
    return Ok{};
}

}  // namespace sgl
