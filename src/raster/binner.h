// SPDX-License-Identifier: MIT
// Stage 5, binning (sort-middle): each set-up primitive is appended to the command list of
// every TileSize x TileSize tile its bounds touch. Lists keep submission order, so a tile
// replays its primitives exactly as submitted; tiles never share pixels, so they can be
// rasterized in any order or in parallel with identical results.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "raster/limits.h"
#include "raster/setup.h"
#include "util/prefetch.h"

namespace sgl {

/// A binned command: the kind of primitive and its index in the batch.
enum class CommandKind : uint32_t { Triangle = 0, Line = 1, Point = 2 };
constexpr uint32_t makeCommand(CommandKind k, uint32_t index) {
    return (uint32_t(k) << 30) | index;
}
constexpr CommandKind commandKind(uint32_t c) { return CommandKind(c >> 30); }
constexpr uint32_t commandIndex(uint32_t c) { return c & ((1u << 30) - 1); }

class Binner {
public:
    /// Tiles covering a width x height framebuffer.
    void resize(int width, int height);
    /// Appends `command` to the list of every tile that `bounds` (pixels, inclusive) touches.
    /// Inline, once per set-up primitive: the range and the rows' lists are taken into locals,
    /// since each append's stores could otherwise alias them (~60 instructions a primitive as
    /// a call, most of a million-triangle frame's binning).
    void bin(uint32_t command, const PixelRect& bounds) {
        if (bounds.empty()) return;
        const int tx0 = std::max(0, bounds.x0 >> TileSizeLog2);
        const int ty0 = std::max(0, bounds.y0 >> TileSizeLog2);
        const int tx1 = std::min(tilesX_ - 1, bounds.x1 >> TileSizeLog2);
        const int ty1 = std::min(tilesY_ - 1, bounds.y1 >> TileSizeLog2);
        const size_t stride = size_t(tilesX_);
        std::vector<uint32_t>* row = tiles_.data() + size_t(ty0) * stride;
        if (tx0 == tx1 && ty0 == ty1) {  // one tile: most primitives of a detailed mesh
            append(row[tx0], command);
            return;
        }
        for (int ty = ty0; ty <= ty1; ++ty, row += stride)
            for (int tx = tx0; tx <= tx1; ++tx) append(row[tx], command);
    }
    void clear();

    int tilesX() const { return tilesX_; }
    int tilesY() const { return tilesY_; }
    const std::vector<uint32_t>& tile(int tx, int ty) const {
        return tiles_[size_t(ty) * size_t(tilesX_) + size_t(tx)];
    }
    /// The pixels of tile (tx, ty), clipped to the framebuffer.
    PixelRect tileRect(int tx, int ty) const;

  private:
    static void append(std::vector<uint32_t>& list, uint32_t command) {
        // The rasterizing threads read this list in the last batch: its next line is requested
        // for writing ahead, so the store need not wait for their copies.
        prefetchForWrite(list.data() + list.size(), CacheLine);
        list.push_back(command);
    }
    int width_ = 0, height_ = 0, tilesX_ = 0, tilesY_ = 0;
    std::vector<std::vector<uint32_t>> tiles_;
};

}  // namespace sgl
