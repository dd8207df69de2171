#pragma once
// "did you mean 'fov'?": the known name nearest to a mistyped one, by optimal-string-alignment
// distance (Levenshtein plus adjacent transpositions, so "fvo" is one edit from "fov").
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace fg::scene {

std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest of `known` when it is close enough to be a typo: at most 2 edits, or a third of
// the name's length for long names. Case is ignored.
std::optional<std::string> closest_name(std::string_view name, std::span<const std::string_view> known);

// "unknown field; did you mean 'fov'?" or "unknown field (known: eye, target, ...)".
std::string unknown_name_message(std::string_view what, std::string_view name,
                                 std::span<const std::string_view> known);

} // namespace fg::scene
