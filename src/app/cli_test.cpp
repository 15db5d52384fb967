// SPDX-License-Identifier: MIT
#include "app/cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "app/catalog.h"

namespace sgl {
namespace {

TEST(ParseImageSize, AcceptsWxH) {
    Result<ImageSize> s = parseImageSize("640x480");
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->width, 640);
    EXPECT_EQ(s->height, 480);
    EXPECT_TRUE(parseImageSize("1X1").ok());
    EXPECT_TRUE(parseImageSize("8192x8192").ok());
    EXPECT_TRUE(parseImageSize("007x3").ok());
}

TEST(ParseImageSize, RejectsMalformedAndOutOfRange) {
    for (const char* bad :
         {"", "x", "abc", "12", "12x", "x12", "0x0", "0x5", "5x0", "-1x4", "+1x4", "1.5x2", " 3x4",
          "3x4 ", "3 x4", "3x4x5", "8193x1", "99999x1", "1x99999999999999999999"}) {
        Result<ImageSize> s = parseImageSize(bad);
        EXPECT_FALSE(s.ok()) << "'" << bad << "' was accepted";
        if (!s.ok()) {
            EXPECT_NE(s.error().message.find(std::string("'") + bad + "'"), std::string::npos)
                << s.error().message;
        }
    }
}

// runCli in-process, for cases that need no files.
int run(std::vector<const char*> args, std::string& out, std::string& err) {
    args.insert(args.begin(), "softgl");
    std::ostringstream o, e;
    const int status = runCli(int(args.size()), args.data(), o, e);
    out = o.str();
    err = e.str();
    return status;
}

TEST(ParsePoint, AcceptsXY) {
    Result<vec2> p = parsePoint("12,34.5");
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p->x, 12.0f);
    EXPECT_EQ(p->y, 34.5f);
    EXPECT_TRUE(parsePoint("-1,0").ok());  // outside the image, but that is checked later
}

TEST(ParsePoint, RejectsMalformed) {
    for (const char* bad :
         {"", ",", "1", "1,", ",1", "1;2", "a,b", "1, 2", "1,2,3", "nan,1", "1,inf", "0x1,2"}) {
        Result<vec2> p = parsePoint(bad);
        EXPECT_FALSE(p.ok()) << "'" << bad << "' was accepted";
        if (!p.ok()) {
            EXPECT_NE(p.error().message.find(std::string("'") + bad + "'"), std::string::npos);
        }
    }
}

TEST(GallerySize, AnimationsAreHalfTheStill) {
    EXPECT_EQ(gallerySizeOfAnimation({820, 461}).width, 410);
    EXPECT_EQ(gallerySizeOfAnimation({820, 461}).height, 230);
    EXPECT_EQ(gallerySizeOfAnimation({1, 1}).width, 1);
    EXPECT_EQ(gallerySizeOfAnimation({3, 1}).height, 1);
}

TEST(RunCli, ListNamesEveryEntryBySection) {
    std::string out, err;
    EXPECT_EQ(run({"list"}, out, err), ExitOk);
    EXPECT_TRUE(err.empty());
    for (const char* heading :
         {"Core scenes (core):", "Assignment tasks (assignment):", "Lecture demos (lecture):"})
        EXPECT_NE(out.find(heading), std::string::npos) << heading;
    EXPECT_LT(out.find("Core scenes"), out.find("Assignment tasks"));
    EXPECT_LT(out.find("Assignment tasks"), out.find("Lecture demos"));
    EXPECT_NE(out.find("  hello-triangle "), std::string::npos);
    EXPECT_NE(out.find("--set factor=1 "), std::string::npos);  // polygon-offset's parameter
}

TEST(RunCli, ListNamesOnly) {
    std::string out, err;
    EXPECT_EQ(run({"list", "--names"}, out, err), ExitOk);
    EXPECT_EQ(size_t(std::count(out.begin(), out.end(), '\n')), catalog().size());
    EXPECT_EQ(out.rfind(catalog()[0].name + "\n", 0), 0u);
}

TEST(RunCli, PickPrintsTheObject) {
    std::string out, err;
    // The orange sphere sits left of the centre of the showcase, the blue cube right.
    EXPECT_EQ(run({"pick", "gouraud-lambert", "--at", "70,128"}, out, err), ExitOk) << err;
    EXPECT_EQ(out, "picked orange sphere (index 0)\n");
    EXPECT_EQ(run({"pick", "gouraud-lambert", "--at", "180,128"}, out, err), ExitOk) << err;
    EXPECT_EQ(out, "picked blue cube (index 1)\n");
    EXPECT_EQ(run({"pick", "gouraud-lambert", "--at", "2,2"}, out, err), ExitOk) << err;
    EXPECT_EQ(out, "picked nothing (index -1)\n");
    // --y-down counts from the top row: near the top edge is background either way.
    EXPECT_EQ(run({"pick", "gouraud-lambert", "--at", "70,2", "--y-down"}, out, err), ExitOk);
    EXPECT_EQ(out, "picked nothing (index -1)\n");
}

TEST(RunCli, ErrorsAreOneLineAndUsageStatus) {
    const std::vector<std::vector<const char*>> cases = {
        {"render", "nope"},
        {"render", "hello-triangle", "--size", "0x0"},
        {"gallery", "--size", "abc"},
        {"render", "hello-triangle", "--time", "x"},
        {"render", "polygon-offset", "--set", "nope=1"},
        {"render", "polygon-offset", "--set", "factor=x"},
        {"render", "polygon-offset", "--set", "factor=100"},
        {"render", "polygon-offset", "--set", "factor"},
        {"pick", "hello-triangle", "--at", "1,1"},
        {"pick", "gouraud-lambert", "--at", "1000,1"},
        {"pick", "gouraud-lambert", "--at", "x"},
        {"pick", "gouraud-lambert"},
        {"animate", "hello-triangle"},
        {"animate", "gouraud-lambert", "--fps", "0"},
        {"animate", "gouraud-lambert", "--fps", "60"},
        {"animate", "gouraud-lambert", "--seconds", "-1"},
        {"animate", "gouraud-lambert", "-o", "out.mp4"},
        {"view", "/no/such/mesh.obj"},
        {"view", "--normals", "bogus", "/no/such/mesh.obj"},
        {"bogus"},
        {},
    };
    for (const auto& args : cases) {
        std::string out, err;
        EXPECT_EQ(run(args, out, err), ExitUsage) << err;
        EXPECT_EQ(err.rfind("softgl: error: ", 0), 0u) << err;
        EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    }
}

}  // namespace
}  // namespace sgl
