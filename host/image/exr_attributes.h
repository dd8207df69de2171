#pragma once
// Header attributes furgather writes into and reads back from OpenEXR files: render settings,
// timings, device name, version. Names should not clash with OpenEXR's standard attributes
// (the writer refuses the required ones); furgather's own use the prefix "furgather/".
#include <map>
#include <string>

namespace fg::image {

struct ExrAttributes {
    std::map<std::string, std::string> strings;
    std::map<std::string, float> floats;
    std::map<std::string, int> ints;
};

// Written into every file unless the caller sets it: FURGATHER_VERSION.
inline constexpr const char* kVersionAttribute = "furgather/version";

} // namespace fg::image
