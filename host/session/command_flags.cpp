#include "session/command_flags.h"

#include "core/error.h"
#include "scene/closest_name.h"
#include "scene/overrides.h"

#include <algorithm>
#include <array>
#include <charconv>

namespace fg::session {
namespace {

// The mode options' flags, in the order render's --help lists them.
constexpr std::array<std::string_view, 3> kModeFlags = {"reference", "reference-rays", "skin-rays"};

bool listed(std::span<const std::string_view> keys, std::string_view key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

} // namespace

uint32_t parse_count(const std::string& flag, const std::string& v, uint32_t lo, uint32_t hi) {
    uint32_t n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (v.empty() || ec != std::errc() || end != v.data() + v.size() || n < lo || n > hi)
        throw UsageError(flag + ": must be an integer in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "], got '" + v + "'");
    return n;
}

const std::string& flag_value(const std::vector<std::string>& args, std::size_t& i) {
    if (i + 1 >= args.size()) throw UsageError(args[i] + " needs a value");
    return args[++i];
}

bool read_shared_flag(const std::vector<std::string>& args, std::size_t& i, ModeOptions& mode,
                      Overrides& overrides) {
    const std::string& a = args[i];
    if (!a.starts_with("--")) return false;
    const std::string key = a.substr(2);
    if (key == "reference") mode.reference = true;
    else if (key == "reference-rays") mode.reference_rays = parse_count(a, flag_value(args, i), 1, 65536);
    else if (key == "skin-rays") mode.skin_rays = parse_count(a, flag_value(args, i), 0, 65536);
    else if (listed(scene::switch_keys(), key)) overrides.emplace_back(key, "on");
    else if (listed(scene::override_keys(), key)) overrides.emplace_back(key, flag_value(args, i));
    else return false;
    return true;
}

std::string mode_usage() {
    const ModeOptions d; // the defaults
    return "  --reference           no cache: every hair sample gathers (--reference-rays each lobe)\n"
           "  --reference-rays N    rays per lobe and sample in reference mode (default " +
           std::to_string(d.reference_rays) + ")\n" +
           "  --skin-rays N         skin gather rays per pixel (default " + std::to_string(d.skin_rays) +
           ")\n";
}

std::vector<std::string_view> shared_flags() {
    std::vector<std::string_view> out(kModeFlags.begin(), kModeFlags.end());
    for (std::string_view k : scene::override_keys()) out.push_back(k);
    for (std::string_view k : scene::switch_keys()) out.push_back(k);
    return out;
}

void unknown_option(std::string_view command, const std::string& arg,
                    std::span<const std::string_view> own) {
    std::vector<std::string_view> known(own.begin(), own.end());
    for (std::string_view k : shared_flags()) known.push_back(k);
    const std::size_t dashes = std::min(arg.find_first_not_of('-'), arg.size());
    std::string msg = std::string(command) + ": unknown option '" + arg + "'";
    if (auto near = scene::closest_name(std::string_view(arg).substr(dashes), known))
        msg += "; did you mean '--" + *near + "'?";
    throw UsageError(msg + " ('furgather " + std::string(command) + " --help' lists the options)");
}

} // namespace fg::session
