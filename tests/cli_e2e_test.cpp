// SPDX-License-Identifier: MIT
// End-to-end tests of the softgl command: the built binary (SOFTGL_BINARY) is run through the
// shell with its output captured, as a user would run it. Every subcommand (list, render,
// animate, view, pick, gallery) and its error cases: exit statuses (and that bad input never
// kills the process with a signal), the single error line, and the files written, read back
// (PNGs with stb_image through util/image.h, GIFs with stb_image's GIF decoder).
#include <gtest/gtest.h>
#include <stb/stb_image.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/catalog.h"
#include "util/image.h"

namespace sgl {
namespace {

namespace fs = std::filesystem;

struct RunResult {
    bool exited = false;  ///< false when killed by a signal (a crash)
    int status = -1;      ///< exit status when exited
    std::string out, err;
};

std::string readFile(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

size_t lineCount(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

size_t linesStartingWith(const std::string& s, const std::string& prefix) {
    std::istringstream in(s);
    size_t n = 0;
    for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
    return n;
}

/// A fresh working folder per test, under the build folder.
fs::path workDir() {
    const testing::TestInfo* t = testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::path(SOFTGL_CLI_WORK_DIR) / t->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// Runs `softgl <args>` in `dir`; `args` is pasted into a shell command line as is.
RunResult runSoftgl(const fs::path& dir, const std::string& args) {
    const std::string cmd =
        "cd '" + dir.string() + "' && '" SOFTGL_BINARY "' " + args + " >stdout.txt 2>stderr.txt";
    const int raw = std::system(cmd.c_str());
    RunResult r;
    r.exited = raw != -1 && WIFEXITED(raw);
    r.status = r.exited ? WEXITSTATUS(raw) : -1;
    r.out = readFile(dir / "stdout.txt");
    r.err = readFile(dir / "stderr.txt");
    return r;
}

/// Expects a usage error: exit status 2, nothing on stdout, one "softgl: error:" line that
/// contains `mentions`.
void expectUsageError(const RunResult& r, const std::string& mentions, const std::string& what) {
    EXPECT_TRUE(r.exited) << what << ": killed by a signal";
    EXPECT_EQ(r.status, 2) << what << ": " << r.err;
    EXPECT_EQ(lineCount(r.err), 1u) << what << ": " << r.err;
    EXPECT_EQ(r.err.rfind("softgl: error: ", 0), 0u) << what << ": " << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << what << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << what << ": " << r.out;
}

/// The entry rendered in-process, as the command should have rendered it.
Image expectedRender(const std::string& name, int w, int h, double t,
                     const std::vector<std::pair<std::string, std::string>>& sets = {}) {
    const CatalogEntry* e = findEntry(name);
    if (!e) {
        ADD_FAILURE() << "no entry " << name;
        return {};
    }
    Result<Params> p = Params::make(e->params, sets, t);
    if (!p) {
        ADD_FAILURE() << p.error().toString();
        return {};
    }
    Result<Image> img = renderEntry(*e, w, h, *p);
    if (!img) {
        ADD_FAILURE() << img.error().toString();
        return {};
    }
    return *img;
}

/// A GIF decoded by stb_image.
struct Gif {
    bool ok = false;
    int width = 0, height = 0;
    std::vector<Image> frames;
    std::vector<int> delaysMs;
};

Gif readGif(const fs::path& path) {
    Gif g;
    const std::string bytes = readFile(path);
    int* delays = nullptr;
    int frames = 0, comp = 0;
    stbi_uc* data =
        stbi_load_gif_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()),
                                  &delays, &g.width, &g.height, &frames, &comp, 4);
    if (!data) return g;
    g.ok = true;
    const size_t frameBytes = size_t(g.width) * size_t(g.height) * 4;
    for (int i = 0; i < frames; ++i) {
        Image f(g.width, g.height);
        std::copy(data + frameBytes * size_t(i), data + frameBytes * size_t(i + 1), f.rgba.begin());
        g.frames.push_back(std::move(f));
        g.delaysMs.push_back(delays[i]);
    }
    stbi_image_free(data);
    stbi_image_free(delays);
    return g;
}

/// Mean absolute RGB difference per channel, 0..255.
double meanDifference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) return 1e9;
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c) sum += std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
    return sum / double(a.width * a.height * 3);
}

// ---------------------------------------------------------------------------------------
// list

TEST(CliList, PrintsEveryEntryBySectionWithItsParameters) {
    const RunResult r = runSoftgl(workDir(), "list");
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(r.err.empty()) << r.err;
    size_t last = 0;
    for (const CatalogEntry& e : catalog()) {
        const size_t at = r.out.find("  " + e.name + " ");
        ASSERT_NE(at, std::string::npos) << e.name;
        EXPECT_GE(at, last) << e.name << " out of catalog order";
        last = at;
        for (const ParamSpec& p : e.params)
            EXPECT_NE(r.out.find("--set " + p.name + "=" + p.defaultValue, at), std::string::npos)
                << e.name << " " << p.name;
    }
    EXPECT_NE(r.out.find("Core scenes (core):"), std::string::npos);
    EXPECT_NE(r.out.find("Assignment tasks (assignment):"), std::string::npos);
    EXPECT_NE(r.out.find("Lecture demos (lecture):"), std::string::npos);
}

TEST(CliList, VerboseAddsExplanations) {
    const RunResult r = runSoftgl(workDir(), "list -v");
    EXPECT_EQ(r.status, 0);
    for (const CatalogEntry& e : catalog())
        EXPECT_NE(r.out.find(e.explanation), std::string::npos) << e.name;
}

// ---------------------------------------------------------------------------------------
// render

TEST(CliRender, WritesThePng) {
    const fs::path dir = workDir();
    const RunResult r = runSoftgl(dir, "render hello-triangle -o x.png --size 40x30 --time 2");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_NE(r.out.find("wrote x.png"), std::string::npos) << r.out;
    Result<Image> img = readPng((dir / "x.png").string());
    ASSERT_TRUE(img.ok()) << img.error().toString();
    EXPECT_TRUE(*img == expectedRender("hello-triangle", 40, 30, 2.0));
}

TEST(CliRender, DefaultsToNamePngAtTheEntrysSizeAndStillTime) {
    const fs::path dir = workDir();
    // One entry of each default size there is.
    std::vector<const CatalogEntry*> picks;
    for (const CatalogEntry& e : catalog()) {
        const bool seen = std::any_of(picks.begin(), picks.end(), [&](const CatalogEntry* p) {
            return p->defaultWidth == e.defaultWidth && p->defaultHeight == e.defaultHeight;
        });
        if (!seen) picks.push_back(&e);
    }
    for (const CatalogEntry* e : picks) {
        const RunResult r = runSoftgl(dir, "render " + e->name);
        ASSERT_EQ(r.status, 0) << e->name << ": " << r.err;
        Result<Image> img = readPng((dir / (e->name + ".png")).string());
        ASSERT_TRUE(img.ok()) << img.error().toString();
        EXPECT_EQ(img->width, e->defaultWidth) << e->name;
        EXPECT_EQ(img->height, e->defaultHeight) << e->name;
        EXPECT_TRUE(*img ==
                    expectedRender(e->name, e->defaultWidth, e->defaultHeight, e->stillTime))
            << e->name;
    }
}

TEST(CliRender, SettingsChangeTheImage) {
    const fs::path dir = workDir();
    const RunResult r =
        runSoftgl(dir, "render polygon-offset --size 64x48 --set factor=0 units=0 -o off.png");
    ASSERT_EQ(r.status, 0) << r.err;
    // Also as separate --set options.
    const RunResult r2 = runSoftgl(
        dir, "render polygon-offset --size 64x48 --set factor=0 --set units=0 -o off2.png");
    ASSERT_EQ(r2.status, 0) << r2.err;
    Result<Image> off = readPng((dir / "off.png").string());
    Result<Image> off2 = readPng((dir / "off2.png").string());
    ASSERT_TRUE(off.ok() && off2.ok());
    const Image expected =
        expectedRender("polygon-offset", 64, 48, 0.0, {{"factor", "0"}, {"units", "0"}});
    EXPECT_TRUE(*off == expected);
    EXPECT_TRUE(*off2 == expected);
    EXPECT_FALSE(*off == expectedRender("polygon-offset", 64, 48, 0.0));  // defaults differ
}

TEST(CliRender, UnknownEntryFails) {
    const fs::path dir = workDir();
    const RunResult r = runSoftgl(dir, "render no-such-scene -o x.png");
    expectUsageError(r, "no task, demo or scene called 'no-such-scene'", "unknown entry");
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(CliRender, BadSettingsFailNamingTheKey) {
    const fs::path dir = workDir();
    struct Case {
        const char* set;
        const char* mentions;
    };
    const Case cases[] = {
        {"bogus=1", "unknown parameter 'bogus'; valid parameters: factor, units"},
        {"factor=abc", "factor=abc: 'abc' is not a number"},
        {"factor=99", "factor=99: out of range -16..16"},
        {"factor=nan", "not a number"},
        {"factor", "'factor' is not key=value"},
        {"=3", "no key"},
    };
    for (const Case& c : cases) {
        expectUsageError(
            runSoftgl(dir, std::string("render polygon-offset -o x.png --set ") + c.set),
            c.mentions, c.set);
    }
    expectUsageError(runSoftgl(dir, "render hello-triangle -o x.png --set a=1"), "no parameters",
                     "hello-triangle a=1");
    expectUsageError(runSoftgl(dir, "render depth-view -o x.png --set linear=maybe"),
                     "linear=maybe: 'maybe' is not true or false", "bool");
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(CliRender, BadSizesFail) {
    const fs::path dir = workDir();
    for (const char* size : {"0x0", "99999x1", "abc", "12x", "x12", "-1x4", "1.5x2", "8193x8", "''",
                             "99999999999999999999x1"}) {
        const RunResult r =
            runSoftgl(dir, std::string("render hello-triangle -o x.png --size ") + size);
        expectUsageError(r, "--size", std::string("--size ") + size);
    }
    expectUsageError(runSoftgl(dir, "gallery --size 0x0 -o g"), "--size", "gallery --size 0x0");
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    EXPECT_FALSE(fs::exists(dir / "g"));
}

TEST(CliRender, BadTimesFail) {
    const fs::path dir = workDir();
    for (const char* t : {"abc", "nan", "inf", "1e999", "2s"})
        expectUsageError(runSoftgl(dir, std::string("render hello-triangle --time ") + t), "--time",
                         std::string("--time ") + t);
}

TEST(CliRender, UnwritableOutputFailsWithExitStatus1) {
    const RunResult r = runSoftgl(workDir(), "render hello-triangle -o no/such/dir/x.png");
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("no/such/dir/x.png"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------------------------------
// The command line as a whole

TEST(Cli, MissingOrUnknownCommandFails) {
    const fs::path dir = workDir();
    expectUsageError(runSoftgl(dir, ""), "subcommand", "no command");
    expectUsageError(runSoftgl(dir, "frobnicate"), "unknown command 'frobnicate'", "frobnicate");
    expectUsageError(runSoftgl(dir, "render"), "NAME", "render without a name");
    expectUsageError(runSoftgl(dir, "render hello-triangle --bogus"), "--bogus", "--bogus");
    expectUsageError(runSoftgl(dir, "list extra"), "extra", "list extra");
}

TEST(Cli, HelpOnEverySubcommand) {
    const fs::path dir = workDir();
    for (const char* args : {"--help", "-h", "list --help", "render --help", "animate --help",
                             "view --help", "pick --help", "gallery --help"}) {
        const RunResult r = runSoftgl(dir, args);
        EXPECT_EQ(r.status, 0) << args;
        EXPECT_NE(r.out.find("Usage: softgl"), std::string::npos) << args << ": " << r.out;
        EXPECT_TRUE(r.err.empty()) << args << ": " << r.err;
    }
    const RunResult v = runSoftgl(dir, "--version");
    EXPECT_EQ(v.status, 0);
    EXPECT_NE(v.out.find("softgl"), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// animate

TEST(CliAnimate, WritesAGifWithTheRightFramesAndDelays) {
    const fs::path dir = workDir();
    const RunResult r =
        runSoftgl(dir, "animate gouraud-lambert --seconds 1 --fps 5 --size 48x32 -o a.gif");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("wrote 5 frames to a.gif"), std::string::npos) << r.out;
    const Gif gif = readGif(dir / "a.gif");
    ASSERT_TRUE(gif.ok) << stbi_failure_reason();
    EXPECT_EQ(gif.width, 48);
    EXPECT_EQ(gif.height, 32);
    ASSERT_EQ(gif.frames.size(), 5u);
    for (size_t i = 0; i < gif.frames.size(); ++i) {
        EXPECT_EQ(gif.delaysMs[i], 200) << i;
        // Frame i is the scene at i / fps seconds, up to the palette's rounding.
        const Image expected = expectedRender("gouraud-lambert", 48, 32, double(i) / 5.0);
        EXPECT_LT(meanDifference(gif.frames[i], expected), 2.0) << "frame " << i;
    }
    // The scene turns: the frames differ.
    EXPECT_GT(meanDifference(gif.frames[0], gif.frames[4]), 1.0);
}

TEST(CliAnimate, DefaultsToTheEntrysLengthAndNameGif) {
    const fs::path dir = workDir();
    const CatalogEntry* e = findEntry("wireframe");
    ASSERT_NE(e, nullptr);
    const RunResult r = runSoftgl(dir, "animate wireframe --fps 2 --size 16x16 -q");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
    const Gif gif = readGif(dir / "wireframe.gif");
    ASSERT_TRUE(gif.ok);
    EXPECT_EQ(gif.frames.size(), size_t(std::lround(e->animationSeconds * 2)));
}

TEST(CliAnimate, WritesAFolderOfNumberedPngs) {
    const fs::path dir = workDir();
    const RunResult r =
        runSoftgl(dir, "animate blinn-phong --seconds 0.5 --fps 4 --size 20x10 -o frames/");
    ASSERT_EQ(r.status, 0) << r.err;
    for (int i = 0; i < 2; ++i) {
        const fs::path p = dir / "frames" / ("blinn-phong-000" + std::to_string(i) + ".png");
        Result<Image> img = readPng(p.string());
        ASSERT_TRUE(img.ok()) << img.error().toString();
        EXPECT_TRUE(*img == expectedRender("blinn-phong", 20, 10, i * 0.25)) << p;
    }
    EXPECT_FALSE(fs::exists(dir / "frames" / "blinn-phong-0002.png"));
    // An existing folder works without the '/'.
    fs::create_directories(dir / "more");
    ASSERT_EQ(
        runSoftgl(dir, "animate blinn-phong --seconds 0.25 --fps 4 --size 8x8 -o more").status, 0);
    EXPECT_TRUE(fs::exists(dir / "more" / "blinn-phong-0000.png"));
}

TEST(CliAnimate, ProgressIsAFewPlainLinesWhenNotATerminal) {
    const fs::path dir = workDir();
    const RunResult r =
        runSoftgl(dir, "animate wireframe --seconds 3 --fps 10 --size 16x9 -o a.gif");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GE(lineCount(r.err), 2u) << r.err;
    EXPECT_LE(lineCount(r.err), 11u) << r.err;
    EXPECT_NE(r.err.find("30/30"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no bar outside a terminal";
}

TEST(CliAnimate, BadArgumentsFail) {
    const fs::path dir = workDir();
    expectUsageError(runSoftgl(dir, "animate hello-triangle"), "give --seconds", "no length");
    expectUsageError(runSoftgl(dir, "animate wireframe --fps 0"), "--fps", "fps 0");
    expectUsageError(runSoftgl(dir, "animate wireframe --fps 60"), "at most 50", "fps 60");
    expectUsageError(runSoftgl(dir, "animate wireframe --fps abc"), "--fps", "fps abc");
    expectUsageError(runSoftgl(dir, "animate wireframe --seconds 0"), "--seconds", "0 s");
    expectUsageError(runSoftgl(dir, "animate wireframe --seconds -2"), "--seconds", "-2 s");
    expectUsageError(runSoftgl(dir, "animate wireframe -o a.mp4"), ".gif", "mp4");
    expectUsageError(runSoftgl(dir, "animate wireframe --set x=1"), "unknown parameter 'x'", "set");
    EXPECT_FALSE(fs::exists(dir / "wireframe.gif"));
    const RunResult r = runSoftgl(dir, "animate wireframe --seconds 0.2 --fps 5 -o no/such/a.gif");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no/such/a.gif"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------------------------------
// pick

TEST(CliPick, ReportsTheObjectAtThePixel) {
    const fs::path dir = workDir();
    RunResult r = runSoftgl(dir, "pick blinn-phong --at 70,128");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "picked orange sphere (index 0)\n");
    r = runSoftgl(dir, "pick blinn-phong --at 180,128");
    EXPECT_EQ(r.out, "picked blue cube (index 1)\n");
    r = runSoftgl(dir, "pick blinn-phong --at 3,250");
    EXPECT_EQ(r.out, "picked nothing (index -1)\n");
    // Sizes scale the image: the same relative point at 128x128.
    r = runSoftgl(dir, "pick blinn-phong --at 35,64 --size 128x128");
    EXPECT_EQ(r.out, "picked orange sphere (index 0)\n");
}

// The same pixel of the two panels: the painter's order draws the red triangle over the
// green one, the Z-buffer shows the green one in front there.
TEST(CliPick, PainterAndZBufferDisagree) {
    const fs::path dir = workDir();
    RunResult r = runSoftgl(dir, "pick painter-vs-zbuffer --at 83,128");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "picked red triangle (painter's algorithm) (index 0)\n");
    r = runSoftgl(dir, "pick painter-vs-zbuffer --at 211,128");
    EXPECT_EQ(r.out, "picked green triangle (Z-buffer) (index 1)\n");
}

TEST(CliPick, Errors) {
    const fs::path dir = workDir();
    expectUsageError(runSoftgl(dir, "pick hello-triangle --at 5,5"),
                     "hello-triangle has no picking", "no picking");
    expectUsageError(runSoftgl(dir, "pick blinn-phong --at 256,5"), "outside the 256x256 image",
                     "outside");
    expectUsageError(runSoftgl(dir, "pick blinn-phong --at 5,-1"), "outside", "negative");
    expectUsageError(runSoftgl(dir, "pick blinn-phong --at 5"), "--at", "no y");
    expectUsageError(runSoftgl(dir, "pick blinn-phong"), "--at", "no --at");
    expectUsageError(runSoftgl(dir, "pick blinn-phong --at 5,5 --set shininess=0"),
                     "shininess=0: out of range", "bad set");
}

// ---------------------------------------------------------------------------------------
// view

TEST(CliView, MissingFilesAreNamed) {
    const fs::path dir = workDir();
    expectUsageError(runSoftgl(dir, "view no-such-mesh.obj"), "'no-such-mesh.obj': no such file",
                     "missing mesh");
    std::ofstream(dir / "tet.off") << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    expectUsageError(runSoftgl(dir, "view tet.off --matcap no-such.png"),
                     "'no-such.png': no such file", "missing matcap");
    expectUsageError(runSoftgl(dir, "view tet.off --normals smooth"), "--normals", "bad normals");
    expectUsageError(runSoftgl(dir, "view"), "MESH", "no mesh");
}

TEST(CliView, RendersThroughTheMeshviewer) {
    const fs::path dir = workDir();
    std::ofstream(dir / "tet.off") << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    const std::string mesh = (dir / "tet.off").string();  // the in-process render reads it too
    const RunResult r = runSoftgl(dir, "view '" + mesh + "' --normals face --size 64x48");
    const CatalogEntry* viewer = findEntry("meshviewer");
    if (!viewer) {
        EXPECT_EQ(r.status, 1);
        EXPECT_NE(r.err.find("meshviewer not available"), std::string::npos) << r.err;
        EXPECT_EQ(lineCount(r.err), 1u) << r.err;
        return;
    }
    ASSERT_EQ(r.status, 0) << r.err;
    Result<Image> img = readPng((dir / "tet.png").string());
    ASSERT_TRUE(img.ok()) << img.error().toString();
    EXPECT_EQ(img->width, 64);
    EXPECT_EQ(img->height, 48);
    EXPECT_TRUE(*img == expectedRender("meshviewer", 64, 48, viewer->stillTime,
                                       {{"mesh", mesh}, {"normals", "face"}}));
}

// ---------------------------------------------------------------------------------------
// gallery

TEST(CliGallery, WritesEveryImageAnimationAndTheIndex) {
    const fs::path dir = workDir();
    const RunResult r = runSoftgl(dir, "gallery -o out/g --size 20x12");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no bar outside a terminal";
    // A few progress lines (entries may add warnings of their own, e.g. a missing asset).
    EXPECT_LE(linesStartingWith(r.err, "gallery: "), 11u) << r.err;
    EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;
    const fs::path g = dir / "out/g";
    const std::string index = readFile(g / "index.html");
    size_t last = 0;
    for (const CatalogEntry& e : catalog()) {
        SCOPED_TRACE(e.name);
        Result<Image> img = readPng((g / (e.name + ".png")).string());
        ASSERT_TRUE(img.ok()) << img.error().toString();
        EXPECT_EQ(img->width, 20);
        EXPECT_EQ(img->height, 12);
        const size_t at = index.find("<section class=\"entry\" id=\"" + e.name + "\">");
        ASSERT_NE(at, std::string::npos);
        EXPECT_GT(at, last) << "gallery order";
        last = at;
        EXPECT_NE(index.find("src=\"" + e.name + ".png\"", at), std::string::npos);
        for (const ParamSpec& p : e.params)
            EXPECT_NE(index.find("<code>" + p.name + "</code>", at), std::string::npos) << p.name;
        const bool animated = e.animated && e.animationSeconds > 0;
        EXPECT_EQ(fs::exists(g / (e.name + ".gif")), animated);
        if (animated) {
            EXPECT_NE(index.find("src=\"" + e.name + ".gif\"", at), std::string::npos);
            const Gif gif = readGif(g / (e.name + ".gif"));
            ASSERT_TRUE(gif.ok);
            EXPECT_EQ(gif.width, 10);
            EXPECT_EQ(gif.height, 6);
            EXPECT_EQ(gif.frames.size(),
                      size_t(std::max(1L, std::lround(e.animationSeconds * 10))));
        }
    }
    // Sections in order, each with its heading.
    const size_t core = index.find("<h2 id=\"core\">"),
                 assignment = index.find("<h2 id=\"assignment\">"),
                 lecture = index.find("<h2 id=\"lecture\">");
    ASSERT_NE(core, std::string::npos);
    ASSERT_NE(assignment, std::string::npos);
    ASSERT_NE(lecture, std::string::npos);
    EXPECT_LT(core, assignment);
    EXPECT_LT(assignment, lecture);
}

TEST(CliGallery, DefaultFolderAndNoAnimations) {
    const fs::path dir = workDir();
    const RunResult r = runSoftgl(dir, "gallery --no-animations --size 8x8 -q");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(linesStartingWith(r.err, "gallery: "), 0u) << "--quiet: " << r.err;
    EXPECT_TRUE(fs::exists(dir / "gallery" / "index.html"));
    for (const CatalogEntry& e : catalog()) {
        EXPECT_TRUE(fs::exists(dir / "gallery" / (e.name + ".png"))) << e.name;
        EXPECT_FALSE(fs::exists(dir / "gallery" / (e.name + ".gif"))) << e.name;
    }
}

TEST(CliGallery, UncreatableFolderFails) {
    const fs::path dir = workDir();
    std::ofstream(dir / "file") << "x";
    const RunResult r = runSoftgl(dir, "gallery -o file/sub -q");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("file/sub"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sgl
