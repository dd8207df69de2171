#include "render/frame_image.h"

#include "image/channel_names.h"

namespace fg::render {

image::Image frame_to_image(const Frame& frame) {
    namespace ch = image::channel;
    image::Image img(int(frame.width), int(frame.height));
    const char* names[] = {ch::kR,         ch::kG,         ch::kB,         ch::kA,
                           ch::kDiffuseR,  ch::kDiffuseG,  ch::kDiffuseB,  ch::kSpecularR,
                           ch::kSpecularG, ch::kSpecularB, ch::kHairCoverage, ch::kDepth};
    std::vector<std::vector<float>*> planes;
    for (const char* n : names) planes.push_back(&img.add(n, ch::default_type(n)).values);
    auto& ids = img.add(ch::kStrandId, ch::default_type(ch::kStrandId)).ids;
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
        const gpu::PixelOut& p = frame.pixels[i];
        const float v[] = {p.beauty.r,   p.beauty.g,   p.beauty.b,   p.beauty.a,
                           p.diffuse.r,  p.diffuse.g,  p.diffuse.b,  p.specular.r,
                           p.specular.g, p.specular.b, p.hair_coverage, p.depth};
        for (std::size_t c = 0; c < planes.size(); ++c) (*planes[c])[i] = v[c];
        ids[i] = p.strand;
    }
    return img;
}

} // namespace fg::render
