// The rasterizer's fixed sizes, in one place: tiles, sub-pixel precision, the guard band and the
// fragment batch. The static_asserts say why the fixed-point arithmetic cannot overflow.
#pragma once

#include <cstdint>

#include "input_limits.h"

namespace folar {

// Screen tiles: each is owned by one worker from the clear to the resolve.
inline constexpr int kTileSize = 64;
// Vertices snap to 1/2^8 of a pixel; pixel centres sit at +0.5.
inline constexpr int kSubPixelBits = 8;
// Guard band: clip x and y to |x|, |y| <= kGuard w, so fixed-point coordinates stay small.
inline constexpr double kGuard = 1024.0;
// Fragments shaded together by the vector path (the lane width of the default batch).
inline constexpr int kFragmentBatch = 8;

// A screen coordinate is at most (kGuard + 1) / 2 * kImageSize.hi pixels from the origin, times
// 2^kSubPixelBits in fixed point: below 2^31, so edge deltas fit in 32 bits and the edge
// function's products (two 32-bit factors) in 64; sums of two products need the 128-bit accumulator.
static_assert((kGuard + 1) / 2 * limits::kImageSize.hi * (1 << kSubPixelBits) < 2147483648.0,
              "fixed-point screen coordinates must stay below 2^31");
static_assert(kTileSize > 0 && (kTileSize & (kTileSize - 1)) == 0, "tiles are a power of two");

}  // namespace folar
