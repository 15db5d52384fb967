// SPDX-License-Identifier: MIT
// End-to-end tests of the softgl command: the built binary (SOFTGL_BINARY) is run through the
// shell with its output captured, as a user would run it. Checks exit statuses (and that bad
// input never kills the process with a signal), the single error line, and written files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/core_scenes.h"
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
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

size_t lineCount(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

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
    const std::string cmd = "cd '" + dir.string() + "' && '" SOFTGL_BINARY "' " + args +
                            " >stdout.txt 2>stderr.txt";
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
    EXPECT_EQ(r.status, 2) << what;
    EXPECT_EQ(lineCount(r.err), 1u) << what << ": " << r.err;
    EXPECT_EQ(r.err.rfind("softgl: error: ", 0), 0u) << what << ": " << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << what << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << what << ": " << r.out;
}

TEST(Cli, ListPrintsEveryScene) {
    const RunResult r = runSoftgl(workDir(), "list");
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_EQ(lineCount(r.out), coreScenes().size());
    for (const CoreScene& s : coreScenes())
        EXPECT_NE(r.out.find(std::string(s.name) + " "), std::string::npos) << s.name;
}

TEST(Cli, RenderWritesThePng) {
    const fs::path dir = workDir();
    const RunResult r = runSoftgl(dir, "render hello-triangle -o x.png --size 40x30 --time 2");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    Result<Image> img = readPng((dir / "x.png").string());
    ASSERT_TRUE(img.ok()) << img.error().toString();
    // The same pixels as rendering in-process.
    SceneParams p;
    p.timeSeconds = 2.0;
    Result<Image> expected = renderCoreScene(*findCoreScene("hello-triangle"), 40, 30, p);
    ASSERT_TRUE(expected.ok());
    EXPECT_TRUE(*img == *expected);
}

TEST(Cli, RenderDefaultsToNamePngAt256) {
    const fs::path dir = workDir();
    const RunResult r = runSoftgl(dir, "render wireframe");
    ASSERT_EQ(r.status, 0) << r.err;
    Result<Image> img = readPng((dir / "wireframe.png").string());
    ASSERT_TRUE(img.ok()) << img.error().toString();
    EXPECT_EQ(img->width, 256);
    EXPECT_EQ(img->height, 256);
}

TEST(Cli, UnknownSceneFails) {
    const fs::path dir = workDir();
    const RunResult r = runSoftgl(dir, "render no-such-scene -o x.png");
    expectUsageError(r, "unknown scene 'no-such-scene'", "unknown scene");
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(Cli, BadSizesFail) {
    const fs::path dir = workDir();
    for (const char* size : {"0x0", "99999x1", "abc", "12x", "x12", "-1x4", "1.5x2", "8193x8",
                             "''", "99999999999999999999x1"}) {
        const RunResult r = runSoftgl(dir, std::string("render hello-triangle -o x.png --size ") + size);
        expectUsageError(r, "--size", std::string("--size ") + size);
    }
    expectUsageError(runSoftgl(dir, "gallery --size 0x0 -o g"), "--size", "gallery --size 0x0");
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    EXPECT_FALSE(fs::exists(dir / "g"));
}

TEST(Cli, BadTimesFail) {
    const fs::path dir = workDir();
    for (const char* t : {"abc", "nan", "inf", "1e999", "2s"})
        expectUsageError(runSoftgl(dir, std::string("render hello-triangle --time ") + t),
                         "--time", std::string("--time ") + t);
}

TEST(Cli, MissingOrUnknownCommandFails) {
    const fs::path dir = workDir();
    expectUsageError(runSoftgl(dir, ""), "subcommand", "no command");
    expectUsageError(runSoftgl(dir, "frobnicate"), "unknown command 'frobnicate'", "frobnicate");
    expectUsageError(runSoftgl(dir, "render"), "NAME", "render without a scene");
    expectUsageError(runSoftgl(dir, "render hello-triangle --bogus"), "--bogus", "--bogus");
    expectUsageError(runSoftgl(dir, "list extra"), "extra", "list extra");
}

TEST(Cli, UnwritableOutputFailsWithExitStatus1) {
    const RunResult r = runSoftgl(workDir(), "render hello-triangle -o no/such/dir/x.png");
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("no/such/dir/x.png"), std::string::npos) << r.err;
}

TEST(Cli, HelpOnEverySubcommand) {
    const fs::path dir = workDir();
    for (const char* args : {"--help", "list --help", "render --help", "gallery --help", "-h"}) {
        const RunResult r = runSoftgl(dir, args);
        EXPECT_EQ(r.status, 0) << args;
        EXPECT_NE(r.out.find("Usage: softgl"), std::string::npos) << args << ": " << r.out;
        EXPECT_TRUE(r.err.empty()) << args << ": " << r.err;
    }
}

TEST(Cli, GalleryWritesEveryImageAndTheIndex) {
    const fs::path dir = workDir();
    const RunResult r = runSoftgl(dir, "gallery -o out/g --size 20x12");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string index = readFile(dir / "out/g/index.html");
    for (const CoreScene& s : coreScenes()) {
        Result<Image> img = readPng((dir / "out/g" / (std::string(s.name) + ".png")).string());
        ASSERT_TRUE(img.ok()) << img.error().toString();
        EXPECT_EQ(img->width, 20);
        EXPECT_EQ(img->height, 12);
        EXPECT_NE(index.find("src=\"" + std::string(s.name) + ".png\""), std::string::npos)
            << s.name;
    }
}

}  // namespace
}  // namespace sgl
