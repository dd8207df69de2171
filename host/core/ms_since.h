#pragma once
// Milliseconds of steady-clock wall time since t0: the set-up and frame timings' one clock.
#include <chrono>

namespace fg {

inline double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace fg
