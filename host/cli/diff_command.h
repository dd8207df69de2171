#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace fg::cli {

// `furgather diff A.exr B.exr [--hair] [--alpha] [--threshold T] [--channels R,G,B]`: A against
// the reference B. Prints relative RMSE, mean absolute and max error, the fraction of pixels
// over the threshold, and the pixel count. Returns 0 (it reports; it does not judge).
int diff_command(const std::vector<std::string>& args, std::FILE* out);

} // namespace fg::cli
