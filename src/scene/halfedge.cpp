// SPDX-License-Identifier: MIT
#include "scene/halfedge.h"

#include <algorithm>

#include "util/check.h"
#include "util/string_printf.h"

namespace sgl {

HalfedgeMesh HalfedgeMesh::fromMesh(const Mesh& mesh, bool computeVertexNormals) {
    HalfedgeMesh he;
    he.vertices_.reserve(mesh.positions.size());
    for (const vec3& p : mesh.positions) he.addVertex(p);
    he.halfedges_.reserve(mesh.faceIndices.size() * 2);
    he.faces_.reserve(size_t(mesh.faceCount()));
    std::vector<int> corners;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        // Indices past the positions would create vertices with no point: drop the face.
        corners.clear();
        bool inRange = true;
        for (uint32_t v : mesh.face(f)) {
            inRange = inRange && v < mesh.positions.size();
            corners.push_back(int(v));
        }
        if (!inRange) {
            he.warn(stringPrintf("face %d dropped: a vertex index is out of range (%zu vertices)",
                                 f, mesh.positions.size()));
            ++he.inputFaces_;
            continue;
        }
        (void)he.addFace(corners);
    }
    he.initBoundaries();
    if (computeVertexNormals) {
        he.computeNormals();
    } else if (mesh.normals.size() == mesh.positions.size()) {
        for (size_t v = 0; v < mesh.normals.size(); ++v) he.vertices_[v].normal = mesh.normals[v];
    }
    return he;
}

Mesh HalfedgeMesh::toMesh() const {
    Mesh m;
    m.positions.reserve(vertices_.size());
    m.normals.reserve(vertices_.size());
    for (const Vertex& v : vertices_) {
        m.positions.push_back(v.point);
        m.normals.push_back(v.normal);
    }
    std::vector<uint32_t> corners;
    for (int f = 0; f < numFaces(); ++f) {
        corners.clear();
        for (int v : faceVertices(f)) corners.push_back(uint32_t(v));
        m.addFace(corners);
    }
    return m;
}

int HalfedgeMesh::addVertex(vec3 p) {
    vertices_.push_back(Vertex{p, vec3(0.0f), -1});
    return numVertices() - 1;
}

void HalfedgeMesh::ensureVertex(int v) {
    if (v >= numVertices()) vertices_.resize(size_t(v) + 1);
}

void HalfedgeMesh::setPoint(int v, vec3 p) {
    CHECK_GE(v, 0);
    ensureVertex(v);
    vertices_[size_t(v)].point = p;
}

void HalfedgeMesh::warn(std::string message) {
    warnings_.push_back(Warning{inputFaces_, std::move(message)});
}

std::optional<int> HalfedgeMesh::addFace(std::initializer_list<int> corners) {
    return addFace(std::span<const int>(corners.begin(), corners.size()));
}

std::optional<int> HalfedgeMesh::addFace(std::span<const int> corners) {
    const int n = int(corners.size());
    // Validate everything first, so a dropped face leaves the mesh untouched.
    std::optional<std::string> problem;
    if (n < 3) problem = stringPrintf("has %d corners (at least 3 needed)", n);
    for (int k = 0; k < n && !problem; ++k) {
        if (corners[size_t(k)] < 0)
            problem = stringPrintf("has a negative vertex index %d", corners[size_t(k)]);
        for (int m = 0; m < k && !problem; ++m)
            if (corners[size_t(m)] == corners[size_t(k)])
                problem = stringPrintf("uses vertex %d twice", corners[size_t(k)]);
    }
    for (int k = 0; k < n && !problem; ++k) {
        int from = corners[size_t(k)], to = corners[size_t((k + 1) % n)];
        int h = findHalfedge(from, to);
        if (h >= 0 && halfedges_[size_t(h)].face >= 0)
            problem = stringPrintf(
                "has half-edge %d->%d, which face %d already has (non-manifold edge or "
                "inconsistent orientation)",
                from, to, halfedges_[size_t(h)].face);
    }
    if (problem) {
        warn("face " + std::to_string(inputFaces_) + " dropped: it " + *problem);
        ++inputFaces_;
        return std::nullopt;
    }
    ++inputFaces_;

    // Create missing vertices and half-edge pairs, then link the face loop.
    const int f = numFaces();
    faces_.push_back(Face{});
    std::vector<int> loop(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
        int from = corners[size_t(k)], to = corners[size_t((k + 1) % n)];
        ensureVertex(std::max(from, to));
        int h = findHalfedge(from, to);
        if (h < 0) {
            // A new edge: this half-edge and its (boundary for now) opposite.
            h = numHalfedges();
            int e = numEdges();
            halfedges_.push_back(Halfedge{to, -1, e, -1, -1, h + 1});
            halfedges_.push_back(Halfedge{from, -1, e, -1, -1, h});
            halfedgeOf_[key(from, to)] = h;
            halfedgeOf_[key(to, from)] = h + 1;
            edges_.push_back(Edge{h});
        }
        halfedges_[size_t(h)].face = f;
        loop[size_t(k)] = h;
    }
    for (int k = 0; k < n; ++k) {
        Halfedge& h = halfedges_[size_t(loop[size_t(k)])];
        h.next = loop[size_t((k + 1) % n)];
        h.prev = loop[size_t((k + n - 1) % n)];
        Vertex& from = vertices_[size_t(corners[size_t(k)])];
        if (from.halfedge < 0) from.halfedge = loop[size_t(k)];
    }
    faces_[size_t(f)].halfedge = loop[0];
    boundariesReady_ = false;
    return f;
}

void HalfedgeMesh::initBoundaries() {
    for (int h = 0; h < numHalfedges(); ++h) {
        if (halfedges_[size_t(h)].face >= 0) continue;
        // h = a -> b has no face. Rotate about b through the faces, starting from b -> a,
        // until the next faceless outgoing half-edge: that one continues the boundary loop.
        int b = halfedges_[size_t(h)].vertex;
        int g = halfedges_[size_t(h)].opposite;
        int steps = 0;
        while (halfedges_[size_t(g)].face >= 0) {
            g = halfedges_[size_t(halfedges_[size_t(g)].prev)].opposite;
            CHECK_LE(++steps, numHalfedges());
        }
        halfedges_[size_t(h)].next = g;
        halfedges_[size_t(g)].prev = h;
        // A boundary vertex starts its one-ring at an outgoing boundary half-edge.
        vertices_[size_t(b)].halfedge = g;
    }
    boundariesReady_ = true;
}

void HalfedgeMesh::computeNormals() {
    auto safeNormalize = [](vec3 v) {
        float len = length(v);
        return len > 0.0f ? v / len : vec3(0.0f);
    };
    for (Vertex& v : vertices_) v.normal = vec3(0.0f);
    for (int f = 0; f < numFaces(); ++f) {
        std::vector<int> corners = faceVertices(f);
        const size_t n = corners.size();
        vec3 sum(0.0f);
        for (size_t k = 0; k < n; ++k) {
            vec3 p0 = vertices_[size_t(corners[k])].point;
            vec3 p1 = vertices_[size_t(corners[(k + 1) % n])].point;
            vec3 p2 = vertices_[size_t(corners[(k + 2) % n])].point;
            sum += cross(p1 - p0, p2 - p0);
        }
        faces_[size_t(f)].normal = safeNormalize(sum);
        for (int v : corners) vertices_[size_t(v)].normal += faces_[size_t(f)].normal;
    }
    for (Vertex& v : vertices_) v.normal = safeNormalize(v.normal);
}

int HalfedgeMesh::findHalfedge(int from, int to) const {
    auto it = halfedgeOf_.find(key(from, to));
    return it == halfedgeOf_.end() ? -1 : it->second;
}

std::vector<int> HalfedgeMesh::outgoingHalfedges(int v) const {
    CHECK(boundariesReady_);
    std::vector<int> out;
    const int start = vertices_[size_t(v)].halfedge;
    if (start < 0) return out;
    int h = start;
    do {
        out.push_back(h);
        h = halfedges_[size_t(halfedges_[size_t(h)].opposite)].next;
        CHECK_LE(out.size(), halfedges_.size());
    } while (h != start);
    return out;
}

std::vector<int> HalfedgeMesh::incomingHalfedges(int v) const {
    std::vector<int> in = outgoingHalfedges(v);
    for (int& h : in) h = halfedges_[size_t(h)].opposite;
    return in;
}

std::vector<int> HalfedgeMesh::adjacentVertices(int v) const {
    std::vector<int> out = outgoingHalfedges(v);
    for (int& h : out) h = halfedges_[size_t(h)].vertex;
    return out;
}

std::vector<int> HalfedgeMesh::adjacentFaces(int v) const {
    std::vector<int> faces;
    for (int h : outgoingHalfedges(v))
        if (halfedges_[size_t(h)].face >= 0) faces.push_back(halfedges_[size_t(h)].face);
    return faces;
}

std::vector<int> HalfedgeMesh::adjacentEdges(int v) const {
    std::vector<int> out = outgoingHalfedges(v);
    for (int& h : out) h = halfedges_[size_t(h)].edge;
    return out;
}

bool HalfedgeMesh::isBoundaryVertex(int v) const {
    const int start = vertices_[size_t(v)].halfedge;
    if (start < 0) return true;
    // initBoundaries points a boundary vertex at an outgoing boundary half-edge.
    CHECK(boundariesReady_);
    return halfedges_[size_t(start)].face < 0;
}

std::vector<int> HalfedgeMesh::faceHalfedges(int f) const {
    std::vector<int> out;
    const int start = faces_[size_t(f)].halfedge;
    int h = start;
    do {
        out.push_back(h);
        h = halfedges_[size_t(h)].next;
        CHECK_LE(out.size(), halfedges_.size());
    } while (h != start);
    return out;
}

std::vector<int> HalfedgeMesh::faceVertices(int f) const {
    // The half-edges start at the first corner, so their from-vertices keep corner order.
    std::vector<int> out = faceHalfedges(f);
    for (int& h : out) h = fromVertex(h);
    return out;
}

std::vector<int> HalfedgeMesh::faceFaces(int f) const {
    std::vector<int> out = faceHalfedges(f);
    for (int& h : out) h = halfedges_[size_t(halfedges_[size_t(h)].opposite)].face;
    return out;
}

std::vector<int> HalfedgeMesh::faceEdges(int f) const {
    std::vector<int> out = faceHalfedges(f);
    for (int& h : out) h = halfedges_[size_t(h)].edge;
    return out;
}

bool HalfedgeMesh::isBoundaryFace(int f) const {
    for (int g : faceFaces(f))
        if (g < 0) return true;
    return false;
}

vec3 HalfedgeMesh::centroid(int f) const {
    std::vector<int> corners = faceVertices(f);
    vec3 sum(0.0f);
    for (int v : corners) sum += vertices_[size_t(v)].point;
    return sum / float(corners.size());
}

std::pair<int, int> HalfedgeMesh::edgeHalfedges(int e) const {
    int h = edges_[size_t(e)].halfedge;
    return {h, halfedges_[size_t(h)].opposite};
}

std::pair<int, int> HalfedgeMesh::edgeVertices(int e) const {
    int h = edges_[size_t(e)].halfedge;
    return {fromVertex(h), toVertex(h)};
}

std::pair<int, int> HalfedgeMesh::edgeFaces(int e) const {
    auto [h, o] = edgeHalfedges(e);
    return {halfedges_[size_t(h)].face, halfedges_[size_t(o)].face};
}

bool HalfedgeMesh::isBoundaryEdge(int e) const {
    auto [f0, f1] = edgeFaces(e);
    return f0 < 0 || f1 < 0;
}

std::vector<int> HalfedgeMesh::boundaryEdges() const {
    std::vector<int> out;
    for (int e = 0; e < numEdges(); ++e)
        if (isBoundaryEdge(e)) out.push_back(e);
    return out;
}

std::vector<std::vector<int>> HalfedgeMesh::boundaryLoops() const {
    CHECK(boundariesReady_);
    std::vector<std::vector<int>> loops;
    std::vector<bool> seen(halfedges_.size(), false);
    for (int h = 0; h < numHalfedges(); ++h) {
        if (halfedges_[size_t(h)].face >= 0 || seen[size_t(h)]) continue;
        std::vector<int> loop;
        int g = h;
        do {
            seen[size_t(g)] = true;
            loop.push_back(g);
            g = halfedges_[size_t(g)].next;
            CHECK_LE(loop.size(), halfedges_.size());
        } while (g != h);
        loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace sgl
