// SPDX-License-Identifier: MIT
#include "raster/framebuffer.h"

#include <algorithm>
#include <cstring>

#include "raster/limits.h"
#include "util/string_printf.h"

namespace sgl {

namespace {

Status checkSize(int width, int height) {
    if (width < 1 || height < 1 || width > MaxViewportDim || height > MaxViewportDim)
        return Error(stringPrintf("framebuffer size %dx%d is outside 1..%d", width, height,
                                  MaxViewportDim));
    return Ok{};
}

}  // namespace

Result<Framebuffer> Framebuffer::create(int width, int height, DepthFormat depth) {
    if (Status s = checkSize(width, height); !s) return s.error();
    Framebuffer fb;
    fb.ownedColor_.assign(size_t(width) * size_t(height) * 4, 0);
    fb.width_ = width;
    fb.height_ = height;
    fb.colorBase_ = fb.ownedColor_.data();
    fb.rowBytes_ = ptrdiff_t(width) * 4;
    fb.yUp_ = true;
    fb.depthFormat_ = depth;
    if (depth != DepthFormat::None) fb.depth_.assign(size_t(width) * size_t(height), 0);
    if (depth == DepthFormat::D24S8) fb.stencil_.assign(size_t(width) * size_t(height), 0);
    return fb;
}

Result<Framebuffer> Framebuffer::wrap(uint8_t* rgba, int width, int height, int rowBytes,
                                      bool yUp, DepthFormat depth) {
    if (Status s = checkSize(width, height); !s) return s.error();
    if (!rgba) return Error("framebuffer colour memory is null");
    if (rowBytes < width * 4)
        return Error(stringPrintf("row of %d bytes is shorter than 4 * width = %d", rowBytes,
                                  width * 4));
    Result<Framebuffer> fb = create(1, 1, depth);
    fb->ownedColor_.clear();
    fb->ownedColor_.shrink_to_fit();
    fb->width_ = width;
    fb->height_ = height;
    fb->colorBase_ = rgba;
    fb->rowBytes_ = rowBytes;
    fb->yUp_ = yUp;
    if (depth != DepthFormat::None) fb->depth_.assign(size_t(width) * size_t(height), 0);
    if (depth == DepthFormat::D24S8) fb->stencil_.assign(size_t(width) * size_t(height), 0);
    return fb;
}

double Framebuffer::depth(int x, int y) const {
    if (depthFormat_ == DepthFormat::None) return 0.0;
    return keyToDepth(depthFormat_, depthKey(x, y));
}

Rect Framebuffer::clearRect(const Rect* scissor) const {
    Rect r{0, 0, width_, height_};
    if (!scissor) return r;
    const int x0 = std::max(0, scissor->x), y0 = std::max(0, scissor->y);
    const int x1 = std::min(width_, scissor->x + std::max(0, scissor->width));
    const int y1 = std::min(height_, scissor->y + std::max(0, scissor->height));
    return Rect{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

namespace {

uint32_t packColor(vec4 rgba) {
    const uint8_t c[4] = {floatToUnorm8(rgba.x), floatToUnorm8(rgba.y), floatToUnorm8(rgba.z),
                          floatToUnorm8(rgba.w)};
    uint32_t packed;
    std::memcpy(&packed, c, 4);
    return packed;
}

bool allChannels(const bool* mask) { return !mask || (mask[0] && mask[1] && mask[2] && mask[3]); }

bool contains(const Rect& outer, const Rect& inner) {
    return inner.width == 0 || inner.height == 0 ||
           (outer.x <= inner.x && outer.y <= inner.y &&
            inner.x + inner.width <= outer.x + outer.width &&
            inner.y + inner.height <= outer.y + outer.height);
}

Rect overlap(const Rect& a, const Rect& b) {
    const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const int x1 = std::min(a.x + a.width, b.x + b.width);
    const int y1 = std::min(a.y + a.height, b.y + b.height);
    return Rect{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

}  // namespace

void Framebuffer::fillColor(Rect r, uint32_t packed, const bool* mask) {
    // `r` by value: the stores below could otherwise alias it, and its fields be read again
    // per store.
    const bool all = allChannels(mask);
    uint8_t c[4];
    std::memcpy(c, &packed, 4);
    // Eight pixels per copy of a 32-byte pattern where all channels are written (the colour
    // may be caller memory of any alignment, so bytes are copied, not 32-bit words).
    uint8_t pattern[32];
    for (int i = 0; i < 8; ++i) std::memcpy(pattern + 4 * i, &packed, 4);
    for (int y = r.y; y < r.y + r.height; ++y) {
        uint8_t* p = color(r.x, y);
        if (all) {
            int x = 0;
            for (; x + 8 <= r.width; x += 8) std::memcpy(p + 4 * x, pattern, 32);
            for (; x < r.width; ++x) std::memcpy(p + 4 * x, &packed, 4);
        } else {
            for (int x = 0; x < r.width; ++x)
                for (int k = 0; k < 4; ++k)
                    if (mask[k]) p[4 * x + k] = c[k];
        }
    }
}

void Framebuffer::fillDepth(Rect r, uint32_t key) {
    // Eight keys per 32-byte copy (GCC's -O2 does not vectorise std::fill).
    uint32_t pattern[8];
    std::fill(pattern, pattern + 8, key);
    for (int y = r.y; y < r.y + r.height; ++y) {
        uint32_t* row = depth_.data() + size_t(y) * size_t(width_) + size_t(r.x);
        int x = 0;
        for (; x + 8 <= r.width; x += 8) std::memcpy(row + x, pattern, sizeof pattern);
        for (; x < r.width; ++x) row[x] = key;
    }
}

void Framebuffer::applyPendingColor(const Rect& area) {
    if (pendingColor_.on)
        fillColor(overlap(area, pendingColor_.rect), pendingColor_.packed, pendingColor_.mask);
}

int Framebuffer::tilesX() const { return (width_ + TileSize - 1) >> TileSizeLog2; }
int Framebuffer::tilesY() const { return (height_ + TileSize - 1) >> TileSizeLog2; }

bool Framebuffer::depthPendingAt(int x, int y) const {
    const Rect& r = pendingDepth_.rect;
    if (x < r.x || y < r.y || x >= r.x + r.width || y >= r.y + r.height) return false;
    return !pendingDepth_
                .applied[size_t(y >> TileSizeLog2) * size_t(tilesX()) + size_t(x >> TileSizeLog2)];
}

void Framebuffer::applyPendingDepth(const Rect& area) {
    if (!pendingDepth_.on) return;
    // Whole tiles, each once: a tile's flag says all of its part of the clear is done, so a
    // later draw's depth writes there are never cleared again.
    const Rect a = overlap(area, Rect{0, 0, width_, height_});
    if (a.width == 0 || a.height == 0) return;
    const int tx0 = a.x >> TileSizeLog2, tx1 = (a.x + a.width - 1) >> TileSizeLog2;
    const int ty0 = a.y >> TileSizeLog2, ty1 = (a.y + a.height - 1) >> TileSizeLog2;
    const size_t tiles = size_t(tilesX());
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx) {
            uint8_t& done = pendingDepth_.applied[size_t(ty) * tiles + size_t(tx)];
            if (done) continue;
            done = 1;
            // The clear's rectangle lies within the buffer (clearRect), so it clips the tile.
            const Rect tile{tx * TileSize, ty * TileSize, TileSize, TileSize};
            fillDepth(overlap(tile, pendingDepth_.rect), pendingDepth_.key);
        }
}

void Framebuffer::clearColor(vec4 rgba, const Rect* scissor, const bool* mask) {
    applyPendingColor(clearRect(nullptr));  // the earlier clear first, as it was asked first
    pendingColor_.on = false;
    fillColor(clearRect(scissor), packColor(rgba), mask);
}

void Framebuffer::clearDepth(double z, const Rect* scissor) {
    if (depthFormat_ == DepthFormat::None) return;
    applyPendingDepth(clearRect(nullptr));
    pendingDepth_.on = false;
    fillDepth(clearRect(scissor), depthToKey(depthFormat_, z));
}

void Framebuffer::deferClearColor(vec4 rgba, const Rect* scissor, const bool* mask) {
    const Rect r = clearRect(scissor);
    // A clear that leaves no pixel of the earlier one showing replaces it; otherwise the
    // earlier one is done now, so that the two apply in order.
    if (!(allChannels(mask) && contains(r, pendingColor_.rect)))
        applyPendingColor(clearRect(nullptr));
    pendingColor_.on = r.width > 0 && r.height > 0;
    pendingColor_.rect = r;
    pendingColor_.packed = packColor(rgba);
    for (int k = 0; k < 4; ++k) pendingColor_.mask[k] = !mask || mask[k];
}

void Framebuffer::deferClearDepth(double z, const Rect* scissor) {
    if (depthFormat_ == DepthFormat::None) return;
    const Rect r = clearRect(scissor);
    if (!contains(r, pendingDepth_.rect)) applyPendingDepth(clearRect(nullptr));
    pendingDepth_.on = r.width > 0 && r.height > 0;
    pendingDepth_.rect = r;
    pendingDepth_.key = depthToKey(depthFormat_, z);
    // No tile has it yet (the same size every frame: no allocation after the first).
    pendingDepth_.applied.assign(size_t(tilesX()) * size_t(tilesY()), 0);
}

void Framebuffer::applyPendingClears(const Rect& area) {
    applyPendingColor(area);
    applyPendingDepth(area);
}

void Framebuffer::resolveClears() {
    if (!clearPending()) return;
    applyPendingClears(Rect{0, 0, width_, height_});
    pendingClearsApplied();
}

Image Framebuffer::readColor() const {
    Image img(width_, height_);
    for (int y = 0; y < height_; ++y)
        std::memcpy(img.pixel(0, height_ - 1 - y), color(0, y), size_t(width_) * 4);
    return img;
}

}  // namespace sgl
