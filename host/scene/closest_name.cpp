#include "scene/closest_name.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace fg::scene {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
    const std::size_t n = a.size(), m = b.size();
    // Three rows of the dynamic programme: i-2, i-1, i.
    std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
    for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
                lower(a[i - 2]) == lower(b[j - 1]))
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
        }
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[m];
}

std::optional<std::string> closest_name(std::string_view name,
                                        std::span<const std::string_view> known) {
    std::optional<std::string> best;
    std::size_t best_d = SIZE_MAX;
    for (std::string_view k : known) {
        const std::size_t d = edit_distance(name, k);
        if (d < best_d) best_d = d, best = std::string(k);
    }
    const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
    if (!best || best_d > limit || best_d >= std::max(name.size(), best->size())) return std::nullopt;
    return best;
}

std::string unknown_name_message(std::string_view what, std::string_view name,
                                 std::span<const std::string_view> known) {
    std::string msg = "unknown " + std::string(what);
    if (auto s = closest_name(name, known)) return msg + "; did you mean '" + *s + "'?";
    msg += " (known: ";
    for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : "") + std::string(known[i]);
    return msg + ")";
}

} // namespace fg::scene
