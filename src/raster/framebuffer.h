// SPDX-License-Identifier: MIT
// The render target: RGBA8 colour and an optional depth(+stencil) buffer, addressed in GL
// window coordinates (row 0 is the bottom row). Colour may live in caller memory (the
// OSMesa-style "render into my buffer" case) or be owned.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "math/vec.h"
#include "raster/depth_format.h"
#include "raster/state.h"
#include "util/aligned.h"
#include "util/error.h"
#include "util/image.h"

namespace sgl {

class Framebuffer {
public:
    /// An owned colour buffer of width x height (1..MaxViewportDim each) and a depth buffer.
    static Result<Framebuffer> create(int width, int height, DepthFormat depth);
    /// Colour in caller memory: `rgba` holds `height` rows of `rowBytes` bytes (>= 4 * width),
    /// row 0 at the bottom when `yUp`, else at the top. The caller keeps it alive.
    static Result<Framebuffer> wrap(uint8_t* rgba, int width, int height, int rowBytes, bool yUp,
                                    DepthFormat depth);

    Framebuffer(Framebuffer&&) noexcept = default;
    Framebuffer& operator=(Framebuffer&&) noexcept = default;

    int width() const { return width_; }
    int height() const { return height_; }
    DepthFormat depthFormat() const { return depthFormat_; }

    /// Pointer to the RGBA8 pixel at window (x, y).
    uint8_t* color(int x, int y) { return colorRow(y) + size_t(x) * 4; }
    const uint8_t* color(int x, int y) const {
        return const_cast<Framebuffer*>(this)->color(x, y);
    }
    uint8_t* colorRow(int y) {
        const int row = yUp_ ? y : height_ - 1 - y;
        return colorBase_ + ptrdiff_t(row) * rowBytes_;
    }
    /// colorRow(y + 1) - colorRow(y), bytes.
    ptrdiff_t colorRowStep() const { return yUp_ ? rowBytes_ : -rowBytes_; }
    /// Stored depth keys (depth_format.h), width * height, row 0 at the bottom. Tiles of a
    /// deferred depth clear not yet applied hold old keys: resolveClears() first (below).
    uint32_t* depthKeys() { return depth_.data(); }
    const uint32_t* depthKeys() const { return depth_.data(); }
    /// The depth key at (x, y), a deferred depth clear's where it is not yet applied.
    uint32_t depthKey(int x, int y) const {
        if (pendingDepth_.on && depthPendingAt(x, y)) return pendingDepth_.key;
        return depth_[size_t(y) * size_t(width_) + size_t(x)];
    }
    /// Window depth at (x, y) in [0, 1] (as depthKey); 0 without a depth buffer.
    double depth(int x, int y) const;

    /// glClear of the colour buffer: within `scissor` if given, per-channel `mask`. Done now
    /// (after any deferred colour clear, which it follows).
    void clearColor(vec4 rgba, const Rect* scissor = nullptr, const bool* mask = nullptr);
    /// glClear of the depth buffer with window depth `z` in [0, 1]. Done now, likewise.
    void clearDepth(double z, const Rect* scissor = nullptr);

    /// Fast clears (issue #5): the clears above, recorded instead of done. Renderer::draw
    /// applies them tile by tile (TileSize tiles of limits.h), on its threads, just before
    /// each tile is rasterized (so the tile is cleared while in cache, and the separate pass
    /// over the buffer goes), and Renderer::resolveClears without a draw. A draw applies the
    /// colour clear to every tile, since the image is the caller's, but the depth clear only
    /// to the tiles it rasterizes: the depth of the others stays deferred, tile by tile,
    /// until a later draw touches them or resolveClears (on a 1920x1080 frame of the bench's
    /// bunny, 387 of the 510 tiles and 6.3 MB of depth writes). Until applied, the
    /// pixels read through color(), colorRow(), depthKeys() and readColor() are the old ones
    /// (depthKey() and depth() give the deferred value): call resolveClears() (or the
    /// renderer's) before reading them. A second deferred clear of a buffer replaces the
    /// first when it covers it with every channel, or else applies the first now.
    void deferClearColor(vec4 rgba, const Rect* scissor = nullptr, const bool* mask = nullptr);
    void deferClearDepth(double z, const Rect* scissor = nullptr);
    bool clearPending() const { return pendingColor_.on || pendingDepth_.on; }
    bool colorClearPending() const { return pendingColor_.on; }
    /// The deferred clears' pixels within `area` (window pixels; for depth, rounded out to
    /// whole tiles, each applied once); they stay deferred. Writes only pixels and the tiles'
    /// own flags, so threads may apply disjoint tile-aligned areas at once.
    void applyPendingClears(const Rect& area);
    /// The deferred colour clear only, likewise.
    void applyPendingColorClear(const Rect& area) { applyPendingColor(area); }
    /// Ends the deferred colour clear, once every pixel has been applied.
    void pendingColorApplied() { pendingColor_.on = false; }
    /// Ends the deferred clears, once every pixel has been applied (applyPendingClears).
    void pendingClearsApplied() { pendingColor_.on = pendingDepth_.on = false; }
    /// Applies the deferred clears now, on this thread.
    void resolveClears();

    /// The colour buffer as an image, top row first.
    Image readColor() const;

private:
    Framebuffer() = default;
    /// The clear rectangle: the whole buffer intersected with `scissor`.
    Rect clearRect(const Rect* scissor) const;
    /// The colour or depth clear of `r` (within the buffer) with value `packed` (RGBA8 bytes)
    /// or `key`, only the channels in `mask` (null: all).
    void fillColor(Rect r, uint32_t packed, const bool* mask);
    void fillDepth(Rect r, uint32_t key);

    /// The pixels of a deferred clear within `area`, for applyPendingClears and for the
    /// clears that must come after it.
    void applyPendingColor(const Rect& area);
    void applyPendingDepth(const Rect& area);

    struct PendingColor {
        bool on = false;
        Rect rect;  ///< within the buffer
        uint32_t packed = 0;
        bool mask[4] = {true, true, true, true};  ///< the channels written
    };
    struct PendingDepth {
        bool on = false;
        Rect rect;
        uint32_t key = 0;
        /// Per TileSize tile, row by row: 1 once the clear has been applied to the tile.
        /// Bytes, so that threads applying different tiles write different objects.
        std::vector<uint8_t> applied;
    };
    int tilesX() const;  ///< TileSize tiles across and up the buffer, the last ones partial
    int tilesY() const;
    /// True when (x, y), inside the buffer, lies in the deferred depth clear's rectangle and
    /// in a tile it has not been applied to.
    bool depthPendingAt(int x, int y) const;

    int width_ = 0, height_ = 0;
    DepthFormat depthFormat_ = DepthFormat::None;
    AlignedVector<uint8_t> ownedColor_;
    uint8_t* colorBase_ = nullptr;
    ptrdiff_t rowBytes_ = 0;
    bool yUp_ = true;
    AlignedVector<uint32_t> depth_;
    AlignedVector<uint8_t> stencil_;  ///< D24S8 only
    PendingColor pendingColor_;
    PendingDepth pendingDepth_;
};

}  // namespace sgl
