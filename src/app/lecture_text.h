// SPDX-License-Identifier: MIT
// A tiny built-in 5x7 bitmap font for labels and statistics in the lecture demos' images
// (the originals show them as HTML next to the canvas). Writes pixels straight into a
// framebuffer's colour, after all drawing; no depth, no blending. Upper-case letters, digits
// and common punctuation; lower case is drawn as upper case, anything else as a box.
#pragma once

#include <string_view>

#include "math/vec.h"
#include "raster/framebuffer.h"

namespace sgl::lecture {

/// Glyph cell in font pixels: 5 x 7 glyphs with one column and two rows of spacing.
constexpr int GlyphWidth = 5, GlyphHeight = 7, GlyphAdvance = 6, LineAdvance = 9;

/// The font scale that suits an image of `height` pixels: 2 at the demos' 480, 1 down to
/// 180, and 0 (no text: labels would cover the picture) below.
int textScaleFor(int height);

/// Width and height in image pixels of `text` (one line per '\n') at `scale`.
int textWidth(std::string_view text, int scale);
int textHeight(std::string_view text, int scale);

/// Draws `text` with its top-left corner at (x, yFromTop), image pixels with the origin at the
/// top left (rows counted from the top, as in the PNG). Each font pixel is a scale x scale
/// square; scale <= 0 draws nothing. When `backdrop` is given, the text's box (plus a margin
/// of `scale`) is filled with it first. Pixels outside the framebuffer are skipped.
void drawText(Framebuffer& fb, int x, int yFromTop, std::string_view text, const vec3& rgb,
              int scale, const vec3* backdrop = nullptr);

}  // namespace sgl::lecture
