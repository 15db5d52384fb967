// SPDX-License-Identifier: MIT
// Animated GIF89a output: an encoder that turns RGBA frames into GIF bytes one frame at a
// time, and a writer that streams them to a file. Each frame gets its own 256-colour palette
// (median cut of its colours, no dithering; exact when a frame has at most 256 colours), and
// the NETSCAPE2.0 extension makes the animation loop. Alpha is ignored: frames are opaque.
// Used by `softgl animate` and `softgl gallery` (app/cli.cpp).
// @see GIF89a specification, https://www.w3.org/Graphics/GIF/spec-gif89a.txt
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "util/error.h"
#include "util/image.h"

namespace sgl {

struct GifOptions {
    /// How often a viewer repeats the animation (NETSCAPE2.0): 0 forever, n > 0 that many
    /// extra times, -1 writes no loop extension (most viewers then play it once).
    int loopCount = 0;
};

/// Largest frame side a GIF can describe (16-bit fields), pixels.
constexpr int MaxGifSide = 65535;
/// Largest frame delay, 1/100 s (16-bit field).
constexpr int MaxGifDelay = 65535;

/// Builds a GIF in memory. Construct, addFrame() one or more times, finish(); takeBytes()
/// hands over what was produced so far (so a writer can stream frame by frame).
class GifEncoder {
  public:
    /// A width x height animation (1..MaxGifSide each; CHECK).
    GifEncoder(int width, int height, GifOptions options = {});

    /// Appends one frame. `frame` must be width x height (CHECK); `delayCentiseconds`
    /// (0..MaxGifDelay, CHECK) is how long it stays on screen, 1/100 s. Many viewers show
    /// delays below 2 as 10.
    void addFrame(const Image& frame, int delayCentiseconds);

    /// Appends the trailer. At least one frame must have been added (CHECK); nothing may
    /// be added afterwards.
    void finish();

    /// The bytes produced since the last call (all of them on the first call).
    std::vector<uint8_t> takeBytes();

    int width() const { return width_; }
    int height() const { return height_; }
    int frameCount() const { return frames_; }

  private:
    int width_, height_;
    int frames_ = 0;
    bool finished_ = false;
    std::vector<uint8_t> bytes_;
};

/// Streams a GIF to a file as frames arrive, so long animations never sit in memory.
class GifWriter {
  public:
    /// Creates (truncates) `path`. Errors name the path.
    static Result<GifWriter> create(const std::string& path, int width, int height,
                                    GifOptions options = {});

    /// Encodes and writes one frame (see GifEncoder::addFrame). Errors name the path.
    Status addFrame(const Image& frame, int delayCentiseconds);
    /// Writes the trailer and closes the file; an animation without frames is an error.
    Status close();

    const std::string& path() const { return path_; }

  private:
    GifWriter(std::string path, std::ofstream file, GifEncoder encoder);
    Status flush();

    std::string path_;
    std::ofstream file_;
    GifEncoder encoder_;
};

namespace detail {

/// GIF's variable-code-size LZW of palette indices (each < 2^minCodeSize) with the given
/// minimum code size (2..8), returned as raw bytes (before the split into sub-blocks).
/// Exposed for tests.
std::vector<uint8_t> lzwCompress(const std::vector<uint8_t>& indices, int minCodeSize);

/// A palette of at most 256 RGB colours for `image` (median cut) and each pixel's index into
/// it, row by row from the top. Exposed for tests.
struct Quantized {
    std::vector<uint8_t> paletteRgb;  ///< 3 bytes per colour
    std::vector<uint8_t> indices;     ///< width * height
};
Quantized quantizeMedianCut(const Image& image);

}  // namespace detail

}  // namespace sgl
