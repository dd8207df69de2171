#pragma once
// The channel names and types of furgather's renders, in OpenEXR's conventions (standard names
// R, G, B, A, Z and id; layers as "layer.channel"). The renderer writes them, the diff command
// and the golden-image tests read them.
//
//   R G B     half   beauty radiance (what the camera sees, the environment included where
//                    the renderer draws it behind the hair)
//   A         half   coverage: fraction of the pixel's samples that hit hair or skin
//   diffuse.R/G/B    half   Kd * L_d (hair) plus skin diffuse, premultiplied like R G B
//   specular.R/G/B   half   Ks * L_s
//   hairCoverage     half   fraction of the pixel's samples on hair (A counts skin too)
//   Z         float  view depth of the nearest hit; +inf where nothing was hit
//   id        uint   strand id at the pixel's centre sample; kNoId where there is no strand
//
// The AOV layers carry no A of their own: compositors use the beauty's A for every layer.
#include "image/image.h"

#include <cstdint>

namespace fg::image::channel {

inline constexpr const char* kR = "R";
inline constexpr const char* kG = "G";
inline constexpr const char* kB = "B";
inline constexpr const char* kA = "A";
inline constexpr const char* kDiffuseR = "diffuse.R";
inline constexpr const char* kDiffuseG = "diffuse.G";
inline constexpr const char* kDiffuseB = "diffuse.B";
inline constexpr const char* kSpecularR = "specular.R";
inline constexpr const char* kSpecularG = "specular.G";
inline constexpr const char* kSpecularB = "specular.B";
inline constexpr const char* kHairCoverage = "hairCoverage";
inline constexpr const char* kDepth = "Z";
inline constexpr const char* kStrandId = "id";

inline constexpr uint32_t kNoId = 0xffffffffu;

// The file type each of the names above is written as: float for depth, uint for ids, half
// for everything else (colour and coverage need no more than half's 11-bit precision).
inline SampleType default_type(const char* name) {
    const std::string n = name;
    if (n == kDepth) return SampleType::Float;
    if (n == kStrandId) return SampleType::Uint;
    return SampleType::Half;
}

} // namespace fg::image::channel
