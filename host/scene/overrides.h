#pragma once
// Command-line overrides of a scene's settings (`--spp 16`, `--cache off`, ...): every setting of
// the table (settings_schema.h) with a flag, checked against the same limits and rules as the
// scene file.
#include "scene/scene.h"
#include "scene/settings_schema.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace fg::scene {

// Sets the setting of flag `key` (without the dashes) from `value`. Throws InputError
// "--spp: must be an integer in [1, 256], got 'x'" (and suggests the nearest key for an unknown
// one); a refused value leaves the scene unchanged. A switch (cull-rays) takes "on" or "off".
void apply_override(Scene& scene, std::string_view key, std::string_view value);

// A value given as itself, not as text: an Integer's, a Number's, a Boolean's or a Choice's.
using SettingValue = std::variant<uint32_t, float, bool, ChoiceName>;

// Sets setting `s` to `value` with apply_override's checks (its refuse rule, its range, its
// check rule) and messages; the viewer's keys step a field this way. The value's type must be
// the setting's.
void set_setting(Scene& scene, const Setting& s, const SettingValue& value);

// Every flag apply_override takes with a value, for the command lines and the usage text.
std::span<const std::string_view> override_keys();
// The flags that take no value (given: on): `furgather render --cull-rays`.
std::span<const std::string_view> switch_keys();

// The usage lines of the overrides, one a flag: "  --spp N  integer in [1, 256] (default 4): ...".
std::string overrides_usage();

// The command line's parsing of one value, for the settings' own hooks.
int64_t override_integer(std::string_view key, std::string_view text, int64_t lo, int64_t hi);
[[noreturn]] void override_error(std::string_view key, const std::string& problem, std::string_view value);

} // namespace fg::scene
