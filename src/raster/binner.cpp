// SPDX-License-Identifier: MIT
#include "raster/binner.h"

#include <algorithm>

#include "raster/limits.h"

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
}

PixelRect Binner::tileRect(int tx, int ty) const {
    return {tx * TileSize, ty * TileSize, std::min(width_, (tx + 1) * TileSize) - 1,
            std::min(height_, (ty + 1) * TileSize) - 1};
}

}  // namespace sgl
