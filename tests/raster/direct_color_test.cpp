// SPDX-License-Identifier: MIT
// Program::directColor (shader.h): the rasterizer evaluates such a program's colour itself
// instead of calling fragment(). For every built-in program that declares it, the image must
// be the one fragment() gives, bit for bit: each is drawn as is and through a wrapper that
// forwards everything but declines directColor, so the generic path runs.
#include <gtest/gtest.h>

#include <random>

#include "raster/pipeline.h"
#include "reference_raster.h"
#include "math/transform.h"
#include "shader/builtin_programs.h"

namespace sgl {
namespace {

class Undirected final : public Program {
public:
    explicit Undirected(const Program& p) : p_(p) {}
    VaryingLayout layout() const override { return p_.layout(); }
    void vertex(const VertexAttribs& in, uint32_t i, VertexOut& out) const override {
        p_.vertex(in, i, out);
    }
    void fragment(FragmentQuad& q) const override { p_.fragment(q); }
    bool readsFragCoord() const override { return p_.readsFragCoord(); }

private:
    const Program& p_;
};

std::vector<uint8_t> draw(const Program& prog, const VertexAttribs& attribs, uint32_t count) {
    constexpr int W = 157, H = 119;
    Framebuffer fb = std::move(Framebuffer::create(W, H, DepthFormat::D24S8).value());
    fb.clearColor(vec4(0.2f, 0.1f, 0.3f, 1.0f));
    fb.clearDepth(1.0);
    Renderer r;
    PipelineState st = harness::fullViewport(fb);
    st.depthTest = true;
    DrawCall dc;
    dc.count = count;
    EXPECT_TRUE(r.draw(fb, st, prog, attribs, dc).ok());
    std::vector<uint8_t> out;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) out.insert(out.end(), fb.color(x, y), fb.color(x, y) + 4);
    return out;
}

TEST(DirectColor, BuiltInProgramsGiveTheirFragmentStagesPixels) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f), c(-0.2f, 1.2f);  // colours clamp
    std::vector<vec4> pos, col, nrm;
    for (int i = 0; i < 3 * 300; ++i) {
        pos.push_back(vec4(u(rng), u(rng), u(rng) * 0.5f - 2.5f, 1.0f));
        col.push_back(vec4(c(rng), c(rng), c(rng), c(rng)));
        nrm.push_back(vec4(u(rng), u(rng), 1.0f, 0.0f));
    }
    VertexAttribs va;
    va.vertexCount = uint32_t(pos.size());
    va.attrib[attrib::Position] = {pos.data(), AttribType::Float, 4};
    va.attrib[attrib::Normal] = {nrm.data(), AttribType::Float, 3, sizeof(vec4)};
    va.attrib[attrib::Color] = {col.data(), AttribType::Float, 4};
    const Transforms xf = Transforms::from(perspectiveDegrees(50.0f, 157.0f / 119.0f, 0.5f, 10.0f),
                                           mat4(1.0f));
    ConstantColorProgram constant;
    constant.xf = xf;
    constant.color = vec4(0.3f, 0.7f, 1.4f, 0.5f);
    VertexColorProgram smooth, flat;
    smooth.xf = flat.xf = xf;
    flat.flat = true;
    GouraudLambertProgram lambert;
    lambert.xf = xf;
    lambert.light = {vec3(0.5f, 1.0f, 0.0f), 3.0f};
    const Program* programs[] = {&constant, &smooth, &flat, &lambert};
    for (size_t i = 0; i < std::size(programs); ++i) {
        DirectColor d;
        ASSERT_TRUE(programs[i]->directColor(d)) << "program " << i;
        const std::vector<uint8_t> direct = draw(*programs[i], va, va.vertexCount);
        const std::vector<uint8_t> generic = draw(Undirected(*programs[i]), va, va.vertexCount);
        size_t background = 0;
        for (size_t p = 0; p < direct.size(); p += 4) background += direct[p] == 51 ? 1 : 0;
        EXPECT_LT(background, direct.size() / 4) << "something was drawn, program " << i;
        EXPECT_TRUE(direct == generic) << "program " << i;
    }
}

}  // namespace
}  // namespace sgl
