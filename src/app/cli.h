// SPDX-License-Identifier: MIT
// The softgl command line (CLI11): list, render, animate, view, pick and gallery over the
// catalog (app/catalog.h). Each subcommand is one Command object in cli.cpp. Errors are
// reported as a single "softgl: error: ..." line on the error stream and a non-zero exit
// status (2 for bad arguments, 1 when well-formed work fails); nothing here exits or aborts.
#pragma once

#include <ostream>
#include <string_view>

#include "math/vec.h"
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

/// Parses "X,Y" (two finite decimal numbers, no spaces), e.g. the window pixel of --at.
Result<vec2> parsePoint(std::string_view text);

/// The size `softgl gallery` gives an entry's animation: half its still size (at least 1
/// pixel a side), so that the GIFs stay small and quick to encode.
ImageSize gallerySizeOfAnimation(ImageSize still);

/// Runs softgl with the given arguments (argv[0] is the program name). Normal output goes
/// to `out` (and --help text), error lines and progress to `err` (a progress bar when `err`
/// is std::cerr on a terminal, otherwise a few plain lines). Returns ExitOk, ExitFailure
/// or ExitUsage.
int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace sgl
