// SPDX-License-Identifier: MIT
// Program::directColor for gl::FixedFunctionProgram (primary colour only: no texture, fog,
// colour sum, alpha test or two-sided lighting): the rasterizer's inline colour gives the
// pixels of fixed function's fragment stage, unlit and lit (direct_color_check.h); with any of
// those features it declines.
#include <string>

#include "direct_color_check.h"
#include "gl/fixed_function.h"

namespace sgl {
namespace {

gl::FixedFunctionState baseState() {
    gl::FixedFunctionState s;
    s.eyeFromObject = mat4(1.0f);
    s.clipFromObject = direct_check::clipFromEye();
    s.texFromObject = mat4(1.0f);
    return s;
}

// `s` smooth and flat (glShadeModel) give fragment()'s pixels.
void expectSmoothAndFlat(gl::FixedFunctionState s, const direct_check::Mesh& mesh,
                         const std::string& what) {
    s.flat = false;
    direct_check::expectSamePixels(gl::FixedFunctionProgram(s), mesh, what.c_str());
    s.flat = true;
    direct_check::expectSamePixels(gl::FixedFunctionProgram(s), mesh, (what + ", flat").c_str());
}

// Lighting on with light 0 at eye-space (1, 2, 0.5).
void lightOne(gl::FixedFunctionState& s) {
    s.lighting.enabled = true;
    s.lighting.lights[0].enabled = true;
    s.lighting.lights[0].position = vec4(1.0f, 2.0f, 0.5f, 1.0f);
}

TEST(FixedFunctionDirectColor, GivesTheFragmentStagesPixels) {
    const direct_check::Mesh mesh;
    gl::FixedFunctionState s = baseState();
    expectSmoothAndFlat(s, mesh, "unlit");
    lightOne(s);
    s.lighting.lights[0].diffuse = vec4(0.9f, 0.8f, 0.7f, 1.0f);
    s.lighting.lights[0].specular = vec4(1.0f, 1.0f, 1.0f, 1.0f);
    s.lighting.lights[0].attenuation[2] = 0.1f;
    s.lighting.front.specular = vec4(0.5f, 0.5f, 0.5f, 1.0f);
    s.lighting.front.shininess = 20.0f;
    s.lighting.colorMaterial = true;
    s.lighting.normalize = true;
    direct_check::expectSamePixels(gl::FixedFunctionProgram(s), mesh, "lit, colour material");
}

// A colour without an array (the current glColor) is the same at every vertex: what is
// constant across the draw is reported as constants, with fragment()'s pixels.
TEST(FixedFunctionDirectColor, ConstantComponentsAreReportedAsConstants) {
    direct_check::Mesh mesh;
    const vec4 current(0.3f, 1.4f, -0.2f, 0.6f);  // clamped per §2.14.6
    mesh.attribs.attrib[attrib::Color] = AttribArray{.constant = current};
    gl::FixedFunctionState s = baseState();
    s.constantColor = current;
    DirectColor d;
    ASSERT_TRUE(gl::FixedFunctionProgram(s).directColor(d));
    EXPECT_EQ(d.count, 0) << "unlit: the clamped current colour";
    EXPECT_EQ(d.constant, vec4(0.3f, 1.0f, 0.0f, 0.6f));
    expectSmoothAndFlat(s, mesh, "unlit, current colour");

    // Lit: alpha is the material's diffuse alpha, or the colour's when colour material tracks
    // the diffuse colour.
    lightOne(s);
    s.lighting.front.diffuse = vec4(0.8f, 0.7f, 0.6f, 0.45f);
    ASSERT_TRUE(gl::FixedFunctionProgram(s).directColor(d));
    EXPECT_EQ(d.count, 3);
    EXPECT_EQ(d.constant.w, 0.45f);
    direct_check::expectSamePixels(gl::FixedFunctionProgram(s), mesh, "lit, material alpha");
    s.lighting.colorMaterial = true;  // GL_AMBIENT_AND_DIFFUSE, both faces
    ASSERT_TRUE(gl::FixedFunctionProgram(s).directColor(d));
    EXPECT_EQ(d.count, 3);
    EXPECT_EQ(d.constant.w, 0.6f);
    direct_check::expectSamePixels(gl::FixedFunctionProgram(s), mesh, "lit, colour alpha");
    s.lighting.colorMaterialMode = GL_SPECULAR;  // the diffuse alpha stays the material's
    ASSERT_TRUE(gl::FixedFunctionProgram(s).directColor(d));
    EXPECT_EQ(d.constant.w, 0.45f);
    direct_check::expectSamePixels(gl::FixedFunctionProgram(s), mesh, "lit, specular tracked");

    // With a colour array the colour material's alpha varies: interpolated.
    const direct_check::Mesh arrays;
    s.constantColor.reset();
    s.lighting.colorMaterialMode = GL_DIFFUSE;
    ASSERT_TRUE(gl::FixedFunctionProgram(s).directColor(d));
    EXPECT_EQ(d.count, 4);
    direct_check::expectSamePixels(gl::FixedFunctionProgram(s), arrays, "lit, colour array");
}

TEST(FixedFunctionDirectColor, DeclinedWhenTheFragmentStageDoesMore) {
    DirectColor d;
    gl::FixedFunctionState s = baseState();
    s.alphaTest = true;
    s.alphaFunc = CompareFunc::Greater;
    EXPECT_FALSE(gl::FixedFunctionProgram(s).directColor(d)) << "alpha test";
    s = baseState();
    s.fog.enabled = true;
    EXPECT_FALSE(gl::FixedFunctionProgram(s).directColor(d)) << "fog";
    s = baseState();
    s.lighting.enabled = true;
    s.lighting.twoSide = true;
    EXPECT_FALSE(gl::FixedFunctionProgram(s).directColor(d)) << "two-sided";
    s = baseState();
    s.lighting.enabled = true;
    s.lighting.separateSpecular = true;
    EXPECT_FALSE(gl::FixedFunctionProgram(s).directColor(d)) << "colour sum";
}

}  // namespace
}  // namespace sgl
