// SPDX-License-Identifier: MIT
// An 8-bit RGBA image in memory, stored top row first (the PNG convention), and PNG I/O.
// Framebuffers (raster/framebuffer.h) store rows bottom first as GL does and convert on read.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "util/error.h"

namespace sgl {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;  ///< width * height * 4 bytes, row 0 is the top row

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0) {}

    uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    const uint8_t* pixel(int x, int y) const {
        return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
    }
    bool operator==(const Image&) const = default;
};

/// Writes an RGBA PNG. The error names the path.
Status writePng(const std::string& path, const Image& image);
/// Reads any PNG as RGBA8. The error names the path and the decoder's reason.
Result<Image> readPng(const std::string& path);

}  // namespace sgl
