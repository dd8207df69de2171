#pragma once
// A rendered frame as the window shows it: one channel turned into 8-bit sRGB, scaled (nearest
// pixel) to the swapchain's size. The colour channels go through the same tone map as the PNG
// preview, so the beauty on screen is the screenshot's PNG. Depth is grey from near (white) to
// far (black) over the frame's own range; coverage is grey; strand ids get a hashed colour; the
// cache points a pixel's samples read (PixelOut::cache_points) a heat map from none (black)
// through blue and red to the frame's maximum (yellow).
#include "render/renderer.h"
#include "viewer/view_controls.h"

#include <cstdint>
#include <vector>

namespace fg::viewer {

// Words with R in the lowest byte, or B there when `bgra`; alpha 255.
std::vector<uint32_t> display_pixels(const render::Frame& frame, Shown shown, uint32_t width,
                                     uint32_t height, bool bgra);

// The largest cache_points of the frame (the heat map's top), for the title bar.
uint32_t max_cache_points(const render::Frame& frame);

} // namespace fg::viewer
