// SPDX-License-Identifier: MIT
// Program::directColor for the built-in programs: the rasterizer's inline colour gives the
// pixels of their fragment stages, bit for bit (direct_color_check.h).
#include "direct_color_check.h"

namespace sgl {
namespace {

using direct_check::expectSamePixels;

TEST(DirectColor, BuiltInProgramsGiveTheirFragmentStagesPixels) {
    const direct_check::Mesh mesh;
    const Transforms xf = Transforms::from(direct_check::clipFromEye(), mat4(1.0f));
    ConstantColorProgram constant;
    constant.xf = xf;
    constant.color = vec4(0.3f, 0.7f, 1.4f, 0.5f);
    expectSamePixels(constant, mesh, "constant colour");
    VertexColorProgram smooth, flat;
    smooth.xf = flat.xf = xf;
    flat.flat = true;
    expectSamePixels(smooth, mesh, "smooth vertex colour");
    expectSamePixels(flat, mesh, "flat vertex colour");
    GouraudLambertProgram lambert;
    lambert.xf = xf;
    lambert.light = {vec3(0.5f, 1.0f, 0.0f), 3.0f};
    expectSamePixels(lambert, mesh, "Gouraud Lambert");
}

}  // namespace
}  // namespace sgl
