// SPDX-License-Identifier: MIT
// The GL differential suite: every tests/gl/programs/NAME.c is built twice with harness.c,
// glprog_NAME_mesa (Mesa's libOSMesa/llvmpipe and libGLU) and glprog_NAME_softgl (libsoftgl),
// and the two images are compared as tests/gl/expectations.txt says:
//   NAME MAX_CHANNEL_DIFF MAX_PIXELS_OVER reason...   (exact: 0 0)
//   NAME pending reason...                            (softgl not built; the test skips)
// A channel may differ by up to MAX_CHANNEL_DIFF; at most MAX_PIXELS_OVER pixels may have a
// channel that differs by more. Each run leaves NAME.mesa.png, NAME.softgl.png and
// NAME.diff.png (differences x32 over a dimmed Mesa image) in the work folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "util/image.h"

namespace {

struct Expectation {
    std::string name;
    bool pending = false;
    int maxChannelDiff = 0;
    int maxPixelsOver = 0;
    std::string reason;
    int line = 0;
};

// Parses expectations.txt; a malformed line becomes an entry whose reason says so, and the
// test for it fails (better than silently dropping a program).
std::vector<Expectation> readExpectations() {
    std::vector<Expectation> out;
    std::ifstream f(GL_DIFF_EXPECTATIONS);
    std::string text;
    int lineNo = 0;
    while (std::getline(f, text)) {
        ++lineNo;
        if (text.empty() || text[0] == '#') continue;
        std::istringstream in(text);
        Expectation e;
        e.line = lineNo;
        std::string second;
        if (!(in >> e.name >> second)) continue;
        if (second == "pending") {
            e.pending = true;
        } else {
            try {
                e.maxChannelDiff = std::stoi(second);
                std::string third;
                in >> third;
                e.maxPixelsOver = std::stoi(third);
            } catch (...) {
                e.maxChannelDiff = -1;  // reported by the test
            }
        }
        std::getline(in >> std::ws, e.reason);
        out.push_back(e);
    }
    return out;
}

const std::vector<Expectation>& expectations() {
    static const std::vector<Expectation> all = readExpectations();
    return all;
}

std::vector<std::string> names() {
    std::vector<std::string> v;
    for (const Expectation& e : expectations()) v.push_back(e.name);
    return v;
}

const Expectation& expectationFor(const std::string& name) {
    for (const Expectation& e : expectations())
        if (e.name == name) return e;
    static const Expectation none;
    return none;
}

// The width and height come from the raw size and the program's config, which the harness
// does not print; the test reads them from the source (`.width = W, .height = H`).
bool programSize(const std::string& name, int& width, int& height) {
    std::ifstream f(std::string(GL_DIFF_SOURCE_DIR) + "/" + name + ".c");
    const std::string src{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
    const auto field = [&](const char* key) {
        const size_t at = src.find(key);
        return at == std::string::npos ? -1 : std::atoi(src.c_str() + at + std::strlen(key));
    };
    width = field(".width =");
    height = field(".height =");
    return width > 0 && height > 0;
}

std::vector<unsigned char> run(const std::string& name, const std::string& impl,
                               const std::string& env, std::string& error) {
    const std::string exe = std::string(GL_DIFF_PROGRAM_DIR) + "/glprog_" + name + "_" + impl;
    const std::string out = std::string(GL_DIFF_WORK_DIR) + "/" + name + "." + impl + ".rgba";
    const std::string log = std::string(GL_DIFF_WORK_DIR) + "/" + name + "." + impl + ".log";
    std::remove(out.c_str());
    const std::string cmd = env + " '" + exe + "' '" + out + "' > '" + log + "' 2>&1";
    if (std::system(cmd.c_str()) != 0) {
        std::ifstream l(log);
        error = "failed: " + cmd + "\n" +
                std::string{std::istreambuf_iterator<char>(l), std::istreambuf_iterator<char>()};
        return {};
    }
    std::ifstream f(out, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Raw rows are bottom first (GL), PNG rows top first.
sgl::Image toImage(const std::vector<unsigned char>& raw, int w, int h) {
    sgl::Image img(w, h);
    for (int y = 0; y < h; ++y)
        std::copy_n(&raw[size_t(h - 1 - y) * size_t(w) * 4], size_t(w) * 4, img.pixel(0, y));
    return img;
}

sgl::Image diffImage(const sgl::Image& a, const sgl::Image& b) {
    sgl::Image d(a.width, a.height);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const uint8_t* p = a.pixel(x, y);
            const uint8_t* q = b.pixel(x, y);
            uint8_t* o = d.pixel(x, y);
            bool same = true;
            for (int c = 0; c < 4; ++c) same = same && p[c] == q[c];
            for (int c = 0; c < 3; ++c)
                o[c] = same ? uint8_t(p[c] / 4)
                            : uint8_t(std::min(255, 64 + 32 * std::abs(int(p[c]) - int(q[c]))));
            o[3] = 255;
        }
    return d;
}

class GlDiff : public ::testing::TestWithParam<std::string> {};

TEST_P(GlDiff, MatchesMesa) {
    const std::string name = GetParam();
    const Expectation& e = expectationFor(name);
    ASSERT_GE(e.maxChannelDiff, 0) << "expectations.txt:" << e.line << ": malformed line";
    ASSERT_FALSE(e.reason.empty()) << "expectations.txt:" << e.line << ": every line needs a "
                                   << "reason (or a description, for exact matches)";
    int w = 0, h = 0;
    ASSERT_TRUE(programSize(name, w, h)) << "no .width/.height in programs/" << name << ".c";
    std::filesystem::create_directories(GL_DIFF_WORK_DIR);
    const std::string base = std::string(GL_DIFF_WORK_DIR) + "/" + name;
    std::string error;
    // Mesa's own allocations are reported as leaks under LeakSanitizer; they are not ours.
    const auto mesa = run(name, "mesa", "ASAN_OPTIONS=detect_leaks=0", error);
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_EQ(mesa.size(), size_t(w) * size_t(h) * 4);
    const sgl::Image mesaImg = toImage(mesa, w, h);
    EXPECT_TRUE(sgl::writePng(base + ".mesa.png", mesaImg).ok());
    // Guard against a vacuous pass (both images blank): every program draws several colours.
    // Checked for pending programs too, so that their Mesa side is ready when softgl is.
    std::set<uint32_t> colours;
    for (size_t i = 0; i < mesa.size(); i += 4)
        colours.insert(uint32_t(mesa[i]) | uint32_t(mesa[i + 1]) << 8 |
                       uint32_t(mesa[i + 2]) << 16);
    EXPECT_GE(colours.size(), 3u) << "Mesa's image has almost nothing in it";
    if (e.pending) GTEST_SKIP() << "pending: " << e.reason;

    const auto ours = run(name, "softgl", "", error);
    ASSERT_TRUE(error.empty()) << error;
    ASSERT_EQ(ours.size(), mesa.size());
    const sgl::Image oursImg = toImage(ours, w, h);
    EXPECT_TRUE(sgl::writePng(base + ".softgl.png", oursImg).ok());
    EXPECT_TRUE(sgl::writePng(base + ".diff.png", diffImage(mesaImg, oursImg)).ok());

    int channels = 0, pixelsOver = 0, maxDiff = 0;
    std::string first;
    for (size_t p = 0; p < mesa.size() / 4; ++p) {
        bool over = false;
        for (int c = 0; c < 4; ++c) {
            const int d = std::abs(int(mesa[p * 4 + c]) - int(ours[p * 4 + c]));
            if (d == 0) continue;
            ++channels;
            maxDiff = std::max(maxDiff, d);
            over = over || d > e.maxChannelDiff;
        }
        if (!over) continue;
        if (pixelsOver++ == 0) {
            const auto rgba = [&](const std::vector<unsigned char>& v) {
                return "(" + std::to_string(v[p * 4]) + "," + std::to_string(v[p * 4 + 1]) + "," +
                       std::to_string(v[p * 4 + 2]) + "," + std::to_string(v[p * 4 + 3]) + ")";
            };
            first = "first at x=" + std::to_string(p % size_t(w)) +
                    " y=" + std::to_string(p / size_t(w)) + " (GL window coordinates): mesa " +
                    rgba(mesa) + " softgl " + rgba(ours);
        }
    }
    EXPECT_LE(pixelsOver, e.maxPixelsOver)
        << pixelsOver << " pixels have a channel off by more than " << e.maxChannelDiff
        << " (allowed: " << e.maxPixelsOver << "); " << channels
        << " channels differ in all, max diff " << maxDiff << "; " << first
        << "\n  images: " << base << ".{mesa,softgl,diff}.png";
}

INSTANTIATE_TEST_SUITE_P(Programs, GlDiff, ::testing::ValuesIn(names()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             return param.param;
                         });

// expectations.txt and programs/ name the same programs, each once.
TEST(GlDiffSuite, EveryProgramHasOneExpectation) {
    std::set<std::string> listed, sources;
    for (const Expectation& e : expectations())
        EXPECT_TRUE(listed.insert(e.name).second) << e.name << " listed twice";
    for (const auto& entry : std::filesystem::directory_iterator(GL_DIFF_SOURCE_DIR))
        if (entry.path().extension() == ".c") sources.insert(entry.path().stem().string());
    for (const std::string& s : sources)
        EXPECT_TRUE(listed.count(s)) << "programs/" << s << ".c has no line in expectations.txt";
    for (const std::string& l : listed)
        EXPECT_TRUE(sources.count(l))
            << "expectations.txt names " << l << " but no programs/" << l << ".c exists";
    EXPECT_GE(sources.size(), 40u);
}

}  // namespace
