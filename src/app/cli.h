// SPDX-License-Identifier: MIT
// The softgl command line (CLI11): `softgl list`, `softgl render NAME`, `softgl gallery`.
// Each subcommand is one Command object in cli.cpp, so adding one (animate, view, pick, ...)
// means one more class and one more line in runCli. Errors are reported as a single line
// on the error stream and a non-zero exit status; nothing here exits or aborts.
#pragma once

#include <ostream>
#include <string_view>

#include "util/error.h"

namespace sgl {

/// Exit statuses of runCli.
constexpr int ExitOk = 0;
constexpr int ExitFailure = 1;  ///< the command was well formed but its work failed
constexpr int ExitUsage = 2;    ///< bad arguments

/// Largest side of an image the command renders, pixels. Below MaxViewportDim on purpose:
/// 8192^2 already needs 512 MiB of colour and depth.
constexpr int MaxImageSide = 8192;

/// An output image size in pixels.
struct ImageSize {
    int width = 0;
    int height = 0;
};

/// Parses "WxH" (decimal, 'x' or 'X' between, no spaces), each side in 1..MaxImageSide.
Result<ImageSize> parseImageSize(std::string_view text);

/// Runs softgl with the given arguments (argv[0] is the program name). Normal output goes
/// to `out` (and --help text), error lines to `err`. Returns ExitOk, ExitFailure or
/// ExitUsage.
int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace sgl
