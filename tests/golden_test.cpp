// SPDX-License-Identifier: MIT
// Golden-image tests: every catalog entry (app/catalog.h: core scenes, assignment tasks and
// lecture demos) rendered at its golden size (goldenSize below) and still time, and compared
// with tests/golden/<name>.png within the tolerance tests/golden/expectations.txt gives it.
// On a mismatch the actual image, the expected one and a diff go to the build folder.
// A new entry fails until it has a line and an image: SOFTGL_UPDATE_GOLDEN=missing adds
// both, SOFTGL_UPDATE_GOLDEN=1 rewrites the images (tests/golden/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/catalog.h"
#include "util/error.h"
#include "util/image.h"

namespace sgl {
namespace {

/// Longest side of a golden image, pixels; the other side keeps the aspect ratio of the
/// entry's default size (820x461 becomes 96x54, 256x256 96x96).
constexpr int GoldenLongSide = 96;

struct GoldenSize {
    int width, height;
};

GoldenSize goldenSize(const CatalogEntry& e) {
    const auto scaled = [](int side, int longSide) {
        return std::max(1, int(std::lround(double(GoldenLongSide) * side / longSide)));
    };
    if (e.defaultWidth >= e.defaultHeight)
        return {GoldenLongSide, scaled(e.defaultHeight, e.defaultWidth)};
    return {scaled(e.defaultWidth, e.defaultHeight), GoldenLongSide};
}

/// The image of `e` the golden test compares: golden size, still time, default parameters.
Result<Image> renderGolden(const CatalogEntry& e) {
    Result<Params> params = Params::make(e.params, e.goldenSettings, e.stillTime);
    if (!params) return params.error();
    const GoldenSize size = goldenSize(e);
    return renderEntry(e, size.width, size.height, *params);
}

const std::string& sourceDir() {
    static const std::string dir = [] {
        const char* env = std::getenv("SOFTGL_SOURCE_DIR");
        return std::string(env && *env ? env : SOFTGL_SOURCE_DIR);
    }();
    return dir;
}
std::string goldenDir() { return sourceDir() + "/tests/golden"; }
std::string goldenPath(std::string_view name) {
    return goldenDir() + "/" + std::string(name) + ".png";
}

/// SOFTGL_UPDATE_GOLDEN: unset, empty or 0 compares; "missing" creates the images and
/// expectation lines that do not exist yet and compares the rest; anything else (1, all)
/// rewrites every image of the tests that run and adds missing lines.
enum class Update { None, Missing, All };

Update updateMode() {
    const char* env = std::getenv("SOFTGL_UPDATE_GOLDEN");
    if (!env || !*env || std::string(env) == "0") return Update::None;
    return std::string(env) == "missing" ? Update::Missing : Update::All;
}
bool updating() { return updateMode() != Update::None; }

/// One line of expectations.txt.
struct Expectation {
    std::string name;
    int maxChannelDiff = 0;  ///< largest |actual - expected| of a channel that counts as equal
    int maxPixels = 0;       ///< how many pixels may differ by more than that
    std::string reason;
    FileLoc loc;
};

/// Parses expectations.txt: "name max_channel_diff max_pixels reason...", '#' comments.
Result<std::vector<Expectation>> loadExpectations(const std::string& path) {
    std::ifstream f(path);
    if (!f) return Error(FileLoc{path, 0, 0}, "cannot open");
    std::vector<Expectation> out;
    std::string line;
    for (int lineNo = 1; std::getline(f, line); ++lineNo) {
        const size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream in(line);
        Expectation e;
        e.loc = FileLoc{path, lineNo, int(first) + 1};
        if (!(in >> e.name >> e.maxChannelDiff >> e.maxPixels))
            return Error(e.loc, "expected: name max_channel_diff max_pixels reason");
        std::getline(in >> std::ws, e.reason);
        if (e.reason.empty())
            return Error(e.loc, "'" + e.name + "' has no reason for its tolerance");
        if (e.maxChannelDiff < 0 || e.maxChannelDiff > 255 || e.maxPixels < 0)
            return Error(e.loc, "'" + e.name + "': tolerances must be 0..255 and >= 0");
        out.push_back(std::move(e));
    }
    return out;
}

const Result<std::vector<Expectation>>& expectations() {
    static const Result<std::vector<Expectation>> e =
        loadExpectations(goldenDir() + "/expectations.txt");
    return e;
}

const Expectation* findExpectation(std::string_view name) {
    if (!expectations()) return nullptr;
    for (const Expectation& e : *expectations())
        if (e.name == name) return &e;
    return nullptr;
}

/// Compares two images of the same size; fills `diff` (differences in red over a dimmed grey
/// copy of `expected`) and returns how many pixels differ by more than `tolerance`.
int compareImages(const Image& actual, const Image& expected, int tolerance, int& maxDiff,
                  Image& diff) {
    diff = Image(actual.width, actual.height);
    int count = 0;
    maxDiff = 0;
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            const uint8_t* a = actual.pixel(x, y);
            const uint8_t* e = expected.pixel(x, y);
            int d = 0;
            for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(a[k]) - int(e[k])));
            maxDiff = std::max(maxDiff, d);
            uint8_t* out = diff.pixel(x, y);
            if (d > tolerance) {
                ++count;
                // Bright enough to see even for a difference of 1.
                out[0] = uint8_t(std::max(96, d));
                out[1] = out[2] = 0;
            } else {
                const int grey = (e[0] + e[1] + e[2]) / 9;
                out[0] = out[1] = out[2] = uint8_t(grey);
            }
            out[3] = 255;
        }
    }
    return count;
}

/// Section and name as a gtest name ("core_hello_triangle"): letters, digits and '_'.
std::string testName(const CatalogEntry& e) {
    std::string s = e.section + "_" + e.name;
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

/// The line SOFTGL_UPDATE_GOLDEN adds for an entry without one: exact, as every image of
/// this deterministic pipeline is; edit the reason if the entry needs a tolerance.
std::string newExpectationLine(const CatalogEntry& e) {
    return e.name + "  0 0  exact: deterministic rendering (line added by SOFTGL_UPDATE_GOLDEN)";
}

TEST(GoldenExpectations, FileParses) {
    ASSERT_TRUE(expectations().ok()) << expectations().error().toString();
}

// A new entry without a golden line and image fails here (and in its GoldenImage test).
// With SOFTGL_UPDATE_GOLDEN set, the missing lines are appended to expectations.txt.
TEST(GoldenExpectations, EveryEntryHasOneLineAndImage) {
    ASSERT_TRUE(expectations().ok()) << expectations().error().toString();
    std::vector<std::string> added;
    for (const CatalogEntry& e : catalog()) {
        const auto n = std::count_if(expectations()->begin(), expectations()->end(),
                                     [&](const Expectation& x) { return x.name == e.name; });
        if (n == 0 && updating()) {
            added.push_back(newExpectationLine(e));
            continue;
        }
        EXPECT_EQ(n, 1) << e.section << " entry '" << e.name << "' needs exactly one line in "
                        << goldenDir() << "/expectations.txt; SOFTGL_UPDATE_GOLDEN=missing "
                        << "adds it and the image (tests/golden/README.md)";
        if (!updating()) {
            EXPECT_TRUE(std::filesystem::exists(goldenPath(e.name)))
                << "no golden image " << goldenPath(e.name)
                << "; create it with SOFTGL_UPDATE_GOLDEN=missing (tests/golden/README.md)";
        }
    }
    if (!added.empty()) {
        std::ofstream f(goldenDir() + "/expectations.txt", std::ios::app);
        for (const std::string& line : added) f << line << '\n';
        ASSERT_TRUE(f.good()) << "cannot append to " << goldenDir() << "/expectations.txt";
        for (const std::string& line : added)
            std::printf("added to expectations.txt: %s\n", line.c_str());
    }
}

TEST(GoldenExpectations, EveryLineNamesAnEntry) {
    ASSERT_TRUE(expectations().ok()) << expectations().error().toString();
    for (const Expectation& e : *expectations())
        EXPECT_NE(findEntry(e.name), nullptr)
            << e.loc.toString() << ": no catalog entry is called '" << e.name
            << "' (remove the line and its image if the entry is gone)";
}

TEST(GoldenSize, KeepsTheAspectWithTheLongSideAt96) {
    CatalogEntry e;
    e.defaultWidth = 820;
    e.defaultHeight = 461;
    EXPECT_EQ(goldenSize(e).width, 96);
    EXPECT_EQ(goldenSize(e).height, 54);
    e.defaultWidth = e.defaultHeight = 256;
    EXPECT_EQ(goldenSize(e).width, 96);
    EXPECT_EQ(goldenSize(e).height, 96);
    e.defaultWidth = 300;
    e.defaultHeight = 600;
    EXPECT_EQ(goldenSize(e).width, 48);
    EXPECT_EQ(goldenSize(e).height, 96);
    e.defaultWidth = 5000;
    e.defaultHeight = 1;
    EXPECT_EQ(goldenSize(e).height, 1);
}

// Rendering twice gives the same bytes: no uninitialised memory, no hidden state between
// renders (every entry clears what it draws on and reads no clock).
TEST(Catalog, RenderingIsRepeatable) {
    for (const CatalogEntry& e : catalog()) {
        Result<Params> p = Params::make(e.params, {}, 1.25);
        ASSERT_TRUE(p.ok()) << e.name << ": " << p.error().toString();
        Result<Image> a = renderEntry(e, 37, 23, *p);
        Result<Image> b = renderEntry(e, 37, 23, *p);
        ASSERT_TRUE(a.ok() && b.ok()) << e.name;
        EXPECT_TRUE(*a == *b) << e.name;
    }
}

// Odd sizes (down to 1x1, and panels narrower than a pixel) render without errors.
TEST(Catalog, RenderAtTinyAndOddSizes) {
    const int sizes[][2] = {{1, 1}, {2, 1}, {1, 3}, {5, 2}, {3, 97}, {131, 7}};
    for (const CatalogEntry& e : catalog()) {
        Result<Params> p = Params::make(e.params, {}, e.stillTime);
        ASSERT_TRUE(p.ok()) << e.name << ": " << p.error().toString();
        for (const auto& wh : sizes) {
            Result<Image> img = renderEntry(e, wh[0], wh[1], *p);
            ASSERT_TRUE(img.ok()) << e.name << " at " << wh[0] << "x" << wh[1] << ": "
                                  << img.error().toString();
            EXPECT_EQ(img->width, wh[0]);
            EXPECT_EQ(img->height, wh[1]);
        }
    }
}

// Parameterised by entry name, so that gtest prints the name.
class GoldenImage : public testing::TestWithParam<std::string> {};

TEST_P(GoldenImage, MatchesReference) {
    const std::string& name = GetParam();
    const CatalogEntry* found = findEntry(name);
    ASSERT_NE(found, nullptr);
    const CatalogEntry& entry = *found;
    Result<Image> actual = renderGolden(entry);
    ASSERT_TRUE(actual.ok()) << actual.error().toString();

    const std::string expectedPath = goldenPath(name);
    if (updateMode() == Update::All ||
        (updateMode() == Update::Missing && !std::filesystem::exists(expectedPath))) {
        Status s = writePng(expectedPath, *actual);
        ASSERT_TRUE(s.ok()) << s.error().toString();
        std::printf("updated %s\n", expectedPath.c_str());
        return;
    }

    const Expectation* tol = findExpectation(name);
    ASSERT_NE(tol, nullptr) << "no line for '" << name << "' in " << goldenDir()
                            << "/expectations.txt";

    // Where the images of a failure go.
    const std::filesystem::path outDir(SOFTGL_GOLDEN_OUT_DIR);
    const auto save = [&](const Image& img, const char* suffix) {
        std::filesystem::create_directories(outDir);
        const std::string p = (outDir / (name + suffix)).string();
        Status s = writePng(p, img);
        return s ? p : "(could not write " + p + ": " + s.error().toString() + ")";
    };

    Result<Image> expected = readPng(expectedPath);
    if (!expected) {
        FAIL() << expected.error().toString() << "\nactual image: " << save(*actual, ".actual.png")
               << "\nto create the golden image run the test with SOFTGL_UPDATE_GOLDEN=missing";
    }
    if (expected->width != actual->width || expected->height != actual->height) {
        FAIL() << expectedPath << " is " << expected->width << "x" << expected->height
               << " but the render is " << actual->width << "x" << actual->height
               << "\nactual image: " << save(*actual, ".actual.png")
               << "\nif the entry's default size changed, rerun with SOFTGL_UPDATE_GOLDEN=1";
    }
    int maxDiff = 0;
    Image diff;
    const int differing = compareImages(*actual, *expected, tol->maxChannelDiff, maxDiff, diff);
    if (differing > tol->maxPixels) {
        ADD_FAILURE() << name << ": " << differing << " pixels differ by more than "
                      << tol->maxChannelDiff << " (allowed: " << tol->maxPixels
                      << "); largest channel difference " << maxDiff << "\n  tolerance from "
                      << tol->loc.toString() << ": " << tol->reason
                      << "\n  actual:   " << save(*actual, ".actual.png")
                      << "\n  expected: " << save(*expected, ".expected.png")
                      << "\n  diff:     " << save(diff, ".diff.png")
                      << "\n  if the change is intended, rerun with SOFTGL_UPDATE_GOLDEN=1";
    }
}

std::vector<std::string> entryNames() {
    std::vector<std::string> r;
    for (const CatalogEntry& e : catalog()) r.push_back(e.name);
    return r;
}

INSTANTIATE_TEST_SUITE_P(Catalog, GoldenImage, testing::ValuesIn(entryNames()),
                         [](const testing::TestParamInfo<std::string>& param) {
                             return testName(*findEntry(param.param));
                         });

}  // namespace
}  // namespace sgl
