#include "scene/settings_json.h"

#include "scene/settings_schema.h"

#include <algorithm>
#include <optional>
#include <vector>

namespace fg::scene {
namespace {

// "diffuse.theta_min": the object "diffuse", its field "theta_min"; "kd": no object.
std::pair<std::string_view, std::string_view> split(std::string_view key) {
    const std::size_t dot = key.find('.');
    if (dot == std::string_view::npos) return {{}, key};
    return {key.substr(0, dot), key.substr(dot + 1)};
}

void fail_on(const JsonObject& o, std::string_view key, const SettingProblem& p) {
    o.fail(p.blame ? setting_name(*p.blame, Via::Json) : std::string(key), p.problem);
}

void read_field(const Setting& s, const JsonObject& o, std::string_view key, Scene& sc,
                const std::filesystem::path& base) {
    if (s.type == SettingType::Custom) {
        s.read_json(o, key, sc, base);
    } else if (auto v = o.find(key)) {
        if (s.refuse)
            if (const std::string why = s.refuse(sc, Via::Json); !why.empty()) o.fail(key, why);
        const SettingRef r = s.ref(sc);
        if (auto pu = std::get_if<uint32_t*>(&r))
            **pu = static_cast<uint32_t>(v->integer(int64_t(s.range.lo), int64_t(s.range.hi)));
        else if (auto pf = std::get_if<float*>(&r))
            **pf = static_cast<float>(v->number(s.range));
        else if (auto pb = std::get_if<bool*>(&r))
            **pb = v->boolean();
        else if (auto pv = std::get_if<glm::vec3*>(&r))
            **pv = v->vec3(s.range);
        else if (auto pe = std::get_if<EnumRef>(&r)) {
            std::vector<std::string_view> names;
            for (const ChoiceName& c : s.choices) names.push_back(c.name);
            const std::string name = v->choice(names);
            for (const ChoiceName& c : s.choices)
                if (c.name == name) pe->set(pe->field, c.value);
        } else if (auto pa = std::get_if<AutoFloatRef>(&r)) {
            if (v->is_string()) {
                v->choice({"auto"});
                *pa->is_auto = true;
            } else {
                *pa->number = static_cast<float>(v->number(s.range));
                *pa->is_auto = false;
            }
        } else if (auto po = std::get_if<std::optional<float>*>(&r)) {
            if (v->is_string()) {
                v->choice({"auto"});
                (*po)->reset();
            } else {
                **po = static_cast<float>(v->number(s.range));
            }
        }
    }
    if (s.check)
        if (const SettingProblem p = s.check(sc, Via::Json); !p.problem.empty()) fail_on(o, key, p);
}

} // namespace

void read_settings_section(const JsonValue& v, std::string_view section, Scene& sc,
                           const std::filesystem::path& base) {
    std::vector<const Setting*> fields;
    std::vector<std::string_view> known; // the section's keys: fields and nested objects
    for (const Setting& s : settings()) {
        if (s.section != section || s.key.empty()) continue;
        fields.push_back(&s);
        const std::string_view head = split(s.key).first.empty() ? s.key : split(s.key).first;
        if (std::find(known.begin(), known.end(), head) == known.end()) known.push_back(head);
    }
    const JsonObject o(v, known);
    // A nested object ("diffuse") is checked for unknown fields when its first field is read.
    std::vector<std::pair<std::string_view, std::optional<JsonObject>>> nested;
    for (const Setting* s : fields) {
        // Plain names, not a structured binding: clang 14 (the fuzz preset's) cannot capture one.
        const std::pair<std::string_view, std::string_view> parts = split(s->key);
        const std::string_view head = parts.first, key = parts.second;
        const JsonObject* in = &o;
        if (!head.empty()) {
            auto it = std::find_if(nested.begin(), nested.end(), [&](const auto& n) { return n.first == head; });
            if (it == nested.end()) {
                std::optional<JsonObject> sub;
                if (o.has(head)) {
                    std::vector<std::string_view> inner;
                    for (const Setting* f : fields)
                        if (split(f->key).first == head) inner.push_back(split(f->key).second);
                    sub.emplace(o.get(head), inner);
                }
                nested.emplace_back(head, std::move(sub));
                it = nested.end() - 1;
            }
            if (!it->second) continue; // the object is left out: its fields keep their defaults
            in = &*it->second;
        }
        read_field(*s, *in, key, sc, base);
    }
}

} // namespace fg::scene
