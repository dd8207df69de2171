#pragma once
// A rendered Frame as an image with every channel of image/channel_names.h.
#include "image/image.h"
#include "render/renderer.h"

namespace fg::render {

image::Image frame_to_image(const Frame& frame);

} // namespace fg::render
