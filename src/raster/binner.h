// SPDX-License-Identifier: MIT
// Stage 5, binning (sort-middle): each set-up primitive is appended to the command list of
// every TileSize x TileSize tile its bounds touch. Lists keep submission order, so a tile
// replays its primitives exactly as submitted; tiles never share pixels, so they can be
// rasterized in any order or in parallel with identical results.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/setup.h"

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
    void bin(uint32_t command, const PixelRect& bounds);
    void clear();

    int tilesX() const { return tilesX_; }
    int tilesY() const { return tilesY_; }
    const std::vector<uint32_t>& tile(int tx, int ty) const {
        return tiles_[size_t(ty) * size_t(tilesX_) + size_t(tx)];
    }
    /// The pixels of tile (tx, ty), clipped to the framebuffer.
    PixelRect tileRect(int tx, int ty) const;
    bool empty() const { return binned_ == 0; }

private:
    int width_ = 0, height_ = 0, tilesX_ = 0, tilesY_ = 0;
    std::vector<std::vector<uint32_t>> tiles_;
    uint64_t binned_ = 0;
};

}  // namespace sgl
