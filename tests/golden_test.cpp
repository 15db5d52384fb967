// SPDX-License-Identifier: MIT
// Golden-image tests: every core scene (app/core_scenes.h) rendered at GoldenSize and compared
// with tests/golden/<name>.png within the tolerance tests/golden/expectations.txt gives it.
// On a mismatch the actual image, the expected one and a diff go to the build folder.
// Regenerate the references with SOFTGL_UPDATE_GOLDEN=1 (see tests/golden/expectations.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/core_scenes.h"
#include "util/error.h"
#include "util/image.h"

namespace sgl {
namespace {

/// The size and time every golden image is rendered at (`softgl gallery --size 96x96` gives
/// the same images, since its default time is 0).
constexpr int GoldenWidth = 96, GoldenHeight = 96;
constexpr double GoldenTime = 0.0;

const std::string& sourceDir() {
    static const std::string dir = [] {
        const char* env = std::getenv("SOFTGL_SOURCE_DIR");
        return std::string(env && *env ? env : SOFTGL_SOURCE_DIR);
    }();
    return dir;
}
std::string goldenDir() { return sourceDir() + "/tests/golden"; }
std::string goldenPath(std::string_view name) { return goldenDir() + "/" + std::string(name) + ".png"; }

bool updating() {
    const char* env = std::getenv("SOFTGL_UPDATE_GOLDEN");
    return env && *env && std::string(env) != "0";
}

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

std::string testName(std::string_view scene) {
    std::string s(scene);
    std::replace(s.begin(), s.end(), '-', '_');  // gtest names: letters, digits, '_'
    return s;
}

TEST(GoldenExpectations, FileParses) {
    ASSERT_TRUE(expectations().ok()) << expectations().error().toString();
}

// A new scene without a golden entry and image fails here (and in its GoldenImage test).
TEST(GoldenExpectations, EveryCoreSceneHasOneEntryAndImage) {
    ASSERT_TRUE(expectations().ok()) << expectations().error().toString();
    for (const CoreScene& s : coreScenes()) {
        const auto n = std::count_if(expectations()->begin(), expectations()->end(),
                                     [&](const Expectation& e) { return e.name == s.name; });
        EXPECT_EQ(n, 1) << "scene '" << s.name << "' needs exactly one line in "
                        << goldenDir() << "/expectations.txt";
        if (!updating()) {
            EXPECT_TRUE(std::filesystem::exists(goldenPath(s.name)))
                << "no golden image " << goldenPath(s.name)
                << "; create it with SOFTGL_UPDATE_GOLDEN=1";
        }
    }
}

TEST(GoldenExpectations, EveryEntryNamesACoreScene) {
    ASSERT_TRUE(expectations().ok()) << expectations().error().toString();
    for (const Expectation& e : *expectations())
        EXPECT_NE(findCoreScene(e.name), nullptr)
            << e.loc.toString() << ": no core scene is called '" << e.name << "'";
}

// Rendering twice gives the same bytes: no uninitialised memory, no hidden state between
// renders (every scene builds its own Renderer and clears what it draws on).
TEST(CoreScenes, RenderingIsRepeatable) {
    for (const CoreScene& s : coreScenes()) {
        SceneParams p;
        p.timeSeconds = 1.25;
        Result<Image> a = renderCoreScene(s, 37, 23, p);
        Result<Image> b = renderCoreScene(s, 37, 23, p);
        ASSERT_TRUE(a.ok() && b.ok()) << s.name;
        EXPECT_TRUE(*a == *b) << s.name;
    }
}

// Odd sizes (down to 1x1, and panels narrower than a pixel) render without errors.
TEST(CoreScenes, RenderAtTinyAndOddSizes) {
    const int sizes[][2] = {{1, 1}, {2, 1}, {1, 3}, {5, 2}, {3, 97}, {131, 7}};
    for (const CoreScene& s : coreScenes()) {
        for (const auto& wh : sizes) {
            Result<Image> img = renderCoreScene(s, wh[0], wh[1], SceneParams{});
            ASSERT_TRUE(img.ok()) << s.name << " at " << wh[0] << "x" << wh[1] << ": "
                                  << img.error().toString();
            EXPECT_EQ(img->width, wh[0]);
            EXPECT_EQ(img->height, wh[1]);
        }
    }
}

class GoldenImage : public testing::TestWithParam<std::string> {};

TEST_P(GoldenImage, MatchesReference) {
    const std::string& name = GetParam();
    const CoreScene* scene = findCoreScene(name);
    ASSERT_NE(scene, nullptr);
    SceneParams params;
    params.timeSeconds = GoldenTime;
    Result<Image> actual = renderCoreScene(*scene, GoldenWidth, GoldenHeight, params);
    ASSERT_TRUE(actual.ok()) << actual.error().toString();

    const std::string expectedPath = goldenPath(name);
    if (updating()) {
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
               << "\nto create the golden image run the test with SOFTGL_UPDATE_GOLDEN=1";
    }
    if (expected->width != actual->width || expected->height != actual->height) {
        FAIL() << expectedPath << " is " << expected->width << "x" << expected->height
               << " but the render is " << actual->width << "x" << actual->height
               << "\nactual image: " << save(*actual, ".actual.png");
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

std::vector<std::string> sceneNames() {
    std::vector<std::string> names;
    for (const CoreScene& s : coreScenes()) names.emplace_back(s.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(CoreScenes, GoldenImage, testing::ValuesIn(sceneNames()),
                         [](const testing::TestParamInfo<std::string>& param) {
                             return testName(param.param);
                         });

}  // namespace
}  // namespace sgl
