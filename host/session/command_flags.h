#pragma once
// The flags `furgather render` and `furgather view` share, read in one place so that the viewer
// takes what the batch renderer takes: the mode options (--reference, --reference-rays N,
// --skin-rays N) and every setting of the settings table with a flag (scene/settings_schema.h),
// those with a value (`--spp 16`) and the switches (`--cull-rays`).
#include "session/render_flow.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fg::session {

// The integer value of option `flag`, in [lo, hi]; a UsageError naming the flag otherwise.
uint32_t parse_count(const std::string& flag, const std::string& v, uint32_t lo, uint32_t hi);

// args[i + 1], with i moved to it; a UsageError "--flag needs a value" when args ends first.
const std::string& flag_value(const std::vector<std::string>& args, std::size_t& i);

// Reads args[i] when it is a shared flag, its value too (i moves past it): a mode option into
// `mode`, a setting into `overrides` (a switch with the value "on"). False when it is not one.
bool read_shared_flag(const std::vector<std::string>& args, std::size_t& i, ModeOptions& mode,
                      Overrides& overrides);

// The usage lines of the mode options, their defaults from ModeOptions.
std::string mode_usage();

// The shared flags' names without the dashes: the mode options', then the settings'.
std::vector<std::string_view> shared_flags();

// The UsageError of an unknown option of `command` ("render"), with the nearest of its own
// flags (`own`) and the shared ones as a suggestion:
// "render: unknown option '--spx'; did you mean '--spp'? ('furgather render --help' lists the options)".
[[noreturn]] void unknown_option(std::string_view command, const std::string& arg,
                                 std::span<const std::string_view> own);

} // namespace fg::session
