// SPDX-License-Identifier: MIT
// Checks Program::directColor (shader.h) against fragment(): the rasterizer evaluates a
// DirectColor program's colour itself; drawing the program as is and through a wrapper that
// declines directColor (so fragment() runs) must give the same pixels. Used by
// tests/raster/direct_color_test.cpp (built-ins) and tests/gl (fixed function).
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "math/transform.h"
#include "raster/pipeline.h"
#include "shader/builtin_programs.h"

namespace sgl::direct_check {

class Undirected final : public Program {
  public:
    explicit Undirected(const Program& p) : p_(p) {}
    VaryingLayout layout() const override { return p_.layout(); }
    void vertex(const VertexAttribs& in, uint32_t i, VertexOut& out) const override {
        p_.vertex(in, i, out);
    }
    void fragment(FragmentQuad& q) const override { p_.fragment(q); }
    bool readsFragCoord() const override { return p_.readsFragCoord(); }
    bool mayDiscard() const override { return p_.mayDiscard(); }

  private:
    const Program& p_;
};

/// 300 random triangles in front of the camera with positions, normals and colours (some out
/// of [0, 1], so clamping matters) in attributes Position, Normal and Color.
struct Mesh {
    std::vector<vec4> pos, nrm, col;
    VertexAttribs attribs;
    Mesh() {
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> u(-1.5f, 1.5f), c(-0.2f, 1.2f);
        for (int i = 0; i < 3 * 300; ++i) {
            pos.push_back(vec4(u(rng), u(rng), u(rng) * 0.5f - 2.5f, 1.0f));
            col.push_back(vec4(c(rng), c(rng), c(rng), c(rng)));
            nrm.push_back(vec4(u(rng), u(rng), 1.0f, 0.0f));
        }
        attribs.vertexCount = uint32_t(pos.size());
        attribs.attrib[attrib::Position] = {pos.data(), AttribType::Float, 4};
        attribs.attrib[attrib::Normal] = {nrm.data(), AttribType::Float, 3, sizeof(vec4)};
        attribs.attrib[attrib::Color] = {col.data(), AttribType::Float, 4};
    }
};

inline mat4 clipFromEye() { return perspectiveDegrees(50.0f, 157.0f / 119.0f, 0.5f, 10.0f); }

inline std::vector<uint8_t> draw(const Program& prog, const Mesh& m, Topology topology) {
    constexpr int W = 157, H = 119;
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D24S8).value());
    fb.clearColor(vec4(0.2f, 0.1f, 0.3f, 1.0f));
    fb.clearDepth(1.0);
    Renderer r;
    PipelineState st;
    st.viewport = {0, 0, W, H};
    st.depthTest = true;
    st.lineWidth = topology == Topology::Lines ? 2.0f : 1.0f;
    DrawCall dc;
    dc.topology = topology;
    dc.count = m.attribs.vertexCount;
    EXPECT_TRUE(r.draw(fb, st, prog, m.attribs, dc).ok());
    std::vector<uint8_t> out;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) out.insert(out.end(), fb.color(x, y), fb.color(x, y) + 4);
    return out;
}

/// `prog` declares directColor, draws something, and gives fragment()'s pixels, as triangles
/// and as lines (each has its own inline path).
inline void expectSamePixels(const Program& prog, const Mesh& m, const char* what) {
    DirectColor d;
    ASSERT_TRUE(prog.directColor(d)) << what;
    for (Topology t : {Topology::Triangles, Topology::Lines, Topology::LineStrip}) {
        const std::vector<uint8_t> direct = draw(prog, m, t);
        const std::vector<uint8_t> generic = draw(Undirected(prog), m, t);
        size_t background = 0;
        for (size_t p = 0; p < direct.size(); p += 4) background += direct[p] == 51 ? 1 : 0;
        EXPECT_LT(background, direct.size() / 4 - 500) << "something is drawn: " << what;
        EXPECT_TRUE(direct == generic) << what << ", topology " << int(t);
    }
}

}  // namespace sgl::direct_check
