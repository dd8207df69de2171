// docs/scene-format.md against the settings table (host/scene/settings_schema.cpp): every field
// of the sections the table reads has one row whose type, default and range agree with its
// descriptor, every row has a descriptor, and every flag is in the command-line paragraph. The
// checker is shown to fail on altered copies of the document.
#include "scene/settings_json.h"
#include "scene/settings_schema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fg::test {
namespace {

using namespace fg::scene;

std::string read_doc() {
    std::ifstream is(std::string(FURGATHER_SOURCE_DIR) + "/docs/scene-format.md");
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

std::string strip(std::string s) {
    std::string out;
    for (char c : s)
        if (c != '`') out += c;
    const std::size_t a = out.find_first_not_of(' '), b = out.find_last_not_of(' ');
    return a == std::string::npos ? "" : out.substr(a, b - a + 1);
}

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::size_t at = 1;
    while (at < line.size()) {
        const std::size_t bar = line.find('|', at);
        if (bar == std::string::npos) break;
        out.push_back(strip(line.substr(at, bar - at)));
        at = bar + 1;
    }
    return out;
}

// "10^6", "1e+06", "4096", "-90" as a number; false when it is none.
bool parse_number(std::string t, double& v) {
    t = strip(t);
    if (const std::size_t caret = t.find('^'); caret != std::string::npos) {
        double b = 0, e = 0;
        if (!parse_number(t.substr(0, caret), b) || !parse_number(t.substr(caret + 1), e)) return false;
        v = std::pow(b, e);
        return true;
    }
    std::size_t used = 0;
    try {
        v = std::stod(t, &used);
    } catch (...) {
        return false;
    }
    return used == t.size();
}

// A documented range: "[a, b]", "(a, b]", "> 0", ">= 0"; false when the text is none of them.
bool parse_range(const std::string& t, Range& r) {
    if (t.starts_with(">= ") || t.starts_with("> ")) {
        r = {0, 1e30, t[1] != '=', false};
        return parse_number(t.substr(t[1] == '=' ? 3 : 2), r.lo);
    }
    if (t.size() < 5 || (t[0] != '[' && t[0] != '(') || (t.back() != ']' && t.back() != ')')) return false;
    const std::size_t comma = t.find(',');
    if (comma == std::string::npos) return false;
    r.lo_open = t[0] == '(';
    r.hi_open = t.back() == ')';
    return parse_number(t.substr(1, comma - 1), r.lo) &&
           parse_number(t.substr(comma + 1, t.size() - comma - 2), r.hi);
}

bool same(double a, double b) { return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b)); }

// The default as documented against the table's: numbers (and colours) by value, the rest as text.
bool same_default(const Setting& s, const std::string& doc) {
    std::string want = default_text(s, Via::Json);
    std::string got = doc;
    std::erase(got, '"');
    std::erase(want, '`');
    if (s.type == SettingType::Integer || s.type == SettingType::Number) {
        double a = 0, b = 0;
        return parse_number(got, a) && parse_number(want, b) && same(a, b);
    }
    if (s.type == SettingType::Colour) {
        std::erase(got, '['), std::erase(got, ']'), std::erase(want, '['), std::erase(want, ']');
        std::stringstream g(got), w(want);
        std::string x, y;
        int n = 0;
        while (std::getline(g, x, ',') && std::getline(w, y, ',')) {
            double a = 0, b = 0;
            if (!parse_number(x, a) || !parse_number(y, b) || !same(a, b)) return false;
            ++n;
        }
        return n == 3;
    }
    return got == want;
}

std::string check_row(const Setting& s, const std::vector<std::string>& c) {
    const std::string name = std::string(s.section) + "." + std::string(s.key);
    std::string type = c[1];
    std::erase(type, '`');
    std::string want_type = doc_type(s);
    std::erase(want_type, '`');
    if (type != want_type) return name + ": type '" + type + "', the table says '" + want_type + "'";
    if (!same_default(s, c[2]))
        return name + ": default '" + c[2] + "', the table says '" + default_text(s, Via::Json) + "'";
    const std::string want_range = range_text(s);
    if (s.type == SettingType::Choice) {
        std::string got = c[3];
        for (std::size_t at; (at = got.find(", ")) != std::string::npos;) got.replace(at, 2, "|");
        if (got != want_range) return name + ": range '" + c[3] + "', the table says '" + want_range + "'";
    } else if (want_range.empty()) {
        if (!c[3].empty()) return name + ": range '" + c[3] + "', the table gives none";
    } else {
        Range r{};
        if (!parse_range(c[3], r)) return name + ": range '" + c[3] + "' is not an interval";
        if (!same(r.lo, s.range.lo) || !same(r.hi, s.range.hi) || r.lo_open != s.range.lo_open ||
            r.hi_open != s.range.hi_open)
            return name + ": range '" + c[3] + "', the table says '" + want_range + "'";
    }
    return "";
}

// Every disagreement between `doc` (the text of docs/scene-format.md) and the settings table.
std::vector<std::string> doc_problems(const std::string& doc) {
    std::vector<std::string> problems;
    for (std::string_view section : kSettingsSections) {
        const std::size_t head = doc.find("\n## " + std::string(section) + "\n");
        if (head == std::string::npos) {
            problems.push_back(std::string(section) + ": no section in the document");
            continue;
        }
        // The section's first table: its header row, the rule, then rows until a line without '|'.
        std::size_t at = doc.find("\n| field |", head);
        std::vector<std::string> documented;
        if (at == std::string::npos) {
            problems.push_back(std::string(section) + ": no table");
            continue;
        }
        std::istringstream lines(doc.substr(at + 1));
        std::string line;
        std::getline(lines, line);
        const std::vector<std::string> header = cells(line);
        if (header.size() < 5 || header[1] != "type" || header[2] != "default" || header[3] != "range") {
            problems.push_back(std::string(section) + ": the table's columns are not field, type, default, range, meaning");
            continue;
        }
        std::getline(lines, line); // | --- |
        while (std::getline(lines, line) && line.starts_with("|")) {
            const std::vector<std::string> c = cells(line);
            if (c.size() < 5) {
                problems.push_back(std::string(section) + ": a row with too few columns: " + line);
                continue;
            }
            documented.push_back(c[0]);
            const Setting* s = find_setting(section, c[0]);
            if (!s) {
                problems.push_back(std::string(section) + "." + c[0] + ": documented, not in the settings table");
                continue;
            }
            if (std::string p = check_row(*s, c); !p.empty()) problems.push_back(p);
        }
        for (const Setting& s : settings())
            if (s.section == section && !s.key.empty() &&
                std::find(documented.begin(), documented.end(), s.key) == documented.end())
                problems.push_back(std::string(section) + "." + std::string(s.key) + ": in the settings table, not documented");
    }
    const std::size_t cli = doc.find("### Command-line overrides");
    const std::string paragraph = cli == std::string::npos ? "" : doc.substr(cli, doc.find("\n## ", cli) - cli);
    for (const Setting& s : settings())
        if (!s.flag.empty() && paragraph.find("`--" + std::string(s.flag)) == std::string::npos)
            problems.push_back("--" + std::string(s.flag) + ": not in the command-line overrides");
    return problems;
}

std::string joined(const std::vector<std::string>& v) {
    std::string t;
    for (const std::string& s : v) t += s + "\n";
    return t;
}

TEST(SettingsDoc, TheDocumentAgreesWithTheSettingsTable) {
    const std::string doc = read_doc();
    ASSERT_FALSE(doc.empty());
    const std::vector<std::string> problems = doc_problems(doc);
    EXPECT_TRUE(problems.empty()) << joined(problems);
}

// The checker on altered copies of the real document: each alteration is found, named.
TEST(SettingsDoc, AnAlteredDocumentFails) {
    const std::string doc = read_doc();
    auto altered = [&](const std::string& from, const std::string& to) {
        const std::size_t at = doc.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        std::string copy = doc;
        if (at != std::string::npos) copy.replace(at, from.size(), to);
        return joined(doc_problems(copy));
    };
    const std::string spp_row = "| `spp` | integer | 4 | [1, 256] |";
    EXPECT_NE(altered(spp_row, "| `spp` | integer | 5 | [1, 256] |").find("render.spp: default '5'"),
              std::string::npos);
    EXPECT_NE(altered(spp_row, "| `spp` | integer | 4 | [1, 255] |").find("render.spp: range '[1, 255]'"),
              std::string::npos);
    EXPECT_NE(altered(spp_row, "| `spp` | number | 4 | [1, 256] |").find("render.spp: type 'number'"),
              std::string::npos);
    EXPECT_NE(altered("| `diffuse_density` | number | 2 | (0, 10^5] |", "| `diffuse_density` | number | 2 | [0, 10^5] |")
                  .find("render.diffuse_density: range"),
              std::string::npos);
    EXPECT_NE(altered("| `kd` | [r, g, b] | [0.35, 0.22, 0.12] |", "| `kd` | [r, g, b] | [0.35, 0.2, 0.12] |")
                  .find("hair_material.kd: default"),
              std::string::npos);
    EXPECT_NE(altered("| `volumetric` | `volumetric`, `raytraced`, `none` |", "| `volumetric` | `volumetric`, `none` |")
                  .find("occlusion.mode: range"),
              std::string::npos);
    const std::string max_row = "| `max_points` | integer | 64 | [1, 4096] | >= `min_points` |\n";
    EXPECT_NE(altered(max_row, "").find("render.max_points: in the settings table, not documented"),
              std::string::npos);
    EXPECT_NE(altered(max_row, max_row + "| `no_such_knob` | integer | 3 | [0, 100] | not a setting |\n")
                  .find("render.no_such_knob: documented, not in the settings table"),
              std::string::npos);
    EXPECT_NE(altered("`--density-scale X`", "`density-scale X`").find("--density-scale: not in the command-line"),
              std::string::npos);
}

} // namespace
} // namespace fg::test
