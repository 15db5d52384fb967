// SPDX-License-Identifier: MIT
// Differential test of the GL layer: each program of gl_program.cpp is run by two
// executables built from that one source, gl_program_mesa (Mesa's libOSMesa, llvmpipe) and
// gl_program_softgl (softgl's library), and the images are compared.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr int Width = 64, Height = 48;  // as gl_program.cpp

std::vector<unsigned char> runProgram(const std::string& exe, const std::string& name,
                                      const std::string& env) {
    const std::string out = std::string(SOFTGL_GL_DIFF_WORK_DIR) + "/" + name + "." +
                            (exe == GL_PROGRAM_MESA ? "mesa" : "softgl") + ".rgba";
    const std::string cmd = env + " '" + exe + "' " + name + " '" + out + "'";
    std::remove(out.c_str());
    if (std::system(cmd.c_str()) != 0) {
        ADD_FAILURE() << "failed: " << cmd;
        return {};
    }
    std::ifstream f(out, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

class GlDiff : public ::testing::TestWithParam<const char*> {};

// Tolerance: colours within 1/255 per channel, because llvmpipe and softgl evaluate the
// (perspective-correct) colour interpolation in different float orders, which can round a
// channel to the neighbouring 8-bit value. Coverage is exact: both follow GL's top-left rule
// with 8 sub-pixel bits (raster/limits.h), so a pixel that differs by more than 1 in any
// channel (covered by one renderer only, or a wrong colour) fails.
TEST_P(GlDiff, MatchesMesa) {
    const char* name = GetParam();
    std::system(("mkdir -p '" + std::string(SOFTGL_GL_DIFF_WORK_DIR) + "'").c_str());
    // Mesa's own allocations are reported as leaks under LeakSanitizer; they are not ours.
    const auto mesa = runProgram(GL_PROGRAM_MESA, name, "ASAN_OPTIONS=detect_leaks=0");
    const auto ours = runProgram(GL_PROGRAM_SOFTGL, name, "");
    ASSERT_EQ(mesa.size(), size_t(Width) * Height * 4);
    ASSERT_EQ(ours.size(), mesa.size());
    // Guard against a vacuous pass (both images blank): each program draws several colours.
    std::set<uint32_t> colours;
    for (size_t i = 0; i < mesa.size(); i += 4)
        colours.insert(uint32_t(mesa[i]) | uint32_t(mesa[i + 1]) << 8 |
                       uint32_t(mesa[i + 2]) << 16);
    EXPECT_GE(colours.size(), 3u) << "Mesa's image has almost nothing in it";
    int bad = 0, maxDiff = 0;
    std::string first;
    for (size_t i = 0; i < mesa.size(); ++i) {
        const int d = std::abs(int(mesa[i]) - int(ours[i]));
        maxDiff = std::max(maxDiff, d);
        if (d > 1) {
            if (bad++ == 0) {
                const size_t p = i / 4;
                first = "first at x=" + std::to_string(p % Width) +
                        " y=" + std::to_string(p / Width) + " channel " + std::to_string(i % 4) +
                        ": mesa " + std::to_string(mesa[i]) + " softgl " + std::to_string(ours[i]);
            }
        }
    }
    EXPECT_EQ(bad, 0) << bad << " channels differ by more than 1 (max " << maxDiff << "); "
                      << first;
}

INSTANTIATE_TEST_SUITE_P(Programs, GlDiff,
                         ::testing::Values("axes", "smooth_triangle", "cube", "flat_shading"));

}  // namespace
