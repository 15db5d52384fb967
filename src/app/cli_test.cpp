// SPDX-License-Identifier: MIT
#include "app/cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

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
    for (const char* bad : {"", "x", "abc", "12", "12x", "x12", "0x0", "0x5", "5x0", "-1x4",
                            "+1x4", "1.5x2", " 3x4", "3x4 ", "3 x4", "3x4x5", "8193x1",
                            "99999x1", "1x99999999999999999999"}) {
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

TEST(RunCli, ListNamesTheScenes) {
    std::string out, err;
    EXPECT_EQ(run({"list"}, out, err), ExitOk);
    EXPECT_NE(out.find("hello-triangle"), std::string::npos);
    EXPECT_TRUE(err.empty());
}

TEST(RunCli, ErrorsAreOneLineAndUsageStatus) {
    const std::vector<std::vector<const char*>> cases = {
        {"render", "nope"},       {"render", "hello-triangle", "--size", "0x0"},
        {"gallery", "--size", "abc"}, {"render", "hello-triangle", "--time", "x"},
        {"bogus"},                {},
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
