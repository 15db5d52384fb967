// SPDX-License-Identifier: MIT
#include "raster/binner.h"

#include <algorithm>

#include "raster/limits.h"
#include "util/prefetch.h"

namespace sgl {

void Binner::resize(int width, int height) {
    width_ = width;
    height_ = height;
    tilesX_ = (width + TileSize - 1) / TileSize;
    tilesY_ = (height + TileSize - 1) / TileSize;
    tiles_.resize(size_t(tilesX_) * size_t(tilesY_));
    clear();
}

void Binner::clear() {
    for (auto& t : tiles_) t.clear();
    binned_ = 0;
}

void Binner::bin(uint32_t command, const PixelRect& b) {
    if (b.empty()) return;
    const int tx0 = std::max(0, b.x0 >> TileSizeLog2), ty0 = std::max(0, b.y0 >> TileSizeLog2);
    const int tx1 = std::min(tilesX_ - 1, b.x1 >> TileSizeLog2);
    const int ty1 = std::min(tilesY_ - 1, b.y1 >> TileSizeLog2);
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx) {
            std::vector<uint32_t>& bin = tiles_[size_t(ty) * size_t(tilesX_) + size_t(tx)];
            // The rasterizing threads read this bin in the last batch: its next line is
            // requested for writing ahead, so the store need not wait for their copies.
            prefetchForWrite(bin.data() + bin.size(), CacheLine);
            bin.push_back(command);
            ++binned_;
        }
}

PixelRect Binner::tileRect(int tx, int ty) const {
    return {tx * TileSize, ty * TileSize, std::min(width_, (tx + 1) * TileSize) - 1,
            std::min(height_, (ty + 1) * TileSize) - 1};
}

}  // namespace sgl
