// SPDX-License-Identifier: MIT
// Every fixed number of the rasterizer, with the reason for its value.
#pragma once

#include <cstdint>

namespace sgl {

/// Sub-pixel precision of snapped window coordinates: 1/256 pixel, as llvmpipe and D3D10+
/// hardware use (GL requires at least 4 bits; 8 keeps slivers stable under animation).
constexpr int SubPixelBits = 8;
constexpr int64_t SubPixelScale = int64_t(1) << SubPixelBits;

/// Largest framebuffer/viewport side (GL_MAX_VIEWPORT_DIMS). Framebuffers are limited to it.
constexpr int MaxViewportDim = 16384;

/// The guard band: x/y are clipped only where window coordinates would leave
/// [-GuardBandPixels, GuardBandPixels]. Snapped coordinates then fit in 24 bits
/// (2^15 px * 2^8 sub-pixels = 2^23), edge-function products in 48 bits, and edge values
/// in int64 with ample headroom. Triangles are never clipped in x/y inside the framebuffer
/// (which lies in [0, MaxViewportDim]), so shared edges stay bit-identical: watertight.
constexpr double GuardBandPixels = 32768.0;

/// Smallest clip w kept: the plane w >= MinClipW is clipped against for every primitive, so
/// the perspective divide never sees w <= 0 even for user matrices with no near plane.
constexpr double MinClipW = 1e-30;

/// Tiles: the framebuffer is split into TileSize x TileSize tiles for binning (llvmpipe uses
/// 64x64: a tile of RGBA8 + D32 is 32 KiB, which stays in L1/L2 while a worker shades it).
constexpr int TileSizeLog2 = 6;
constexpr int TileSize = 1 << TileSizeLog2;

/// Most vertices a polygon can have after clipping a triangle against the 7 planes
/// (3 + one per plane).
constexpr int MaxClippedVertices = 3 + 7;

/// Widest line and largest point, pixels (GL_ALIASED_LINE_WIDTH_RANGE / POINT_SIZE_RANGE).
constexpr float MaxLineWidth = 255.0f;
constexpr float MaxPointSize = 255.0f;

}  // namespace sgl
