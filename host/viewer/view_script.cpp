#include "viewer/view_script.h"

#include "core/error.h"

#include <GLFW/glfw3.h>

#include <cctype>
#include <fstream>
#include <sstream>
#include <string>

namespace fg::viewer {
namespace {

int key_code(const std::string& name) {
    if (name.size() == 1) {
        const char c = char(std::toupper(static_cast<unsigned char>(name[0])));
        if (c >= 'A' && c <= 'Z') return GLFW_KEY_A + (c - 'A');
        if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
        if (c == '[') return GLFW_KEY_LEFT_BRACKET;
        if (c == ']') return GLFW_KEY_RIGHT_BRACKET;
    }
    if (name == "escape") return GLFW_KEY_ESCAPE;
    return -1;
}

} // namespace

std::vector<ScriptAction> load_script(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": cannot read the script");
    std::vector<ScriptAction> actions;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        std::string op;
        if (!(words >> op)) continue;
        auto fail = [&](const std::string& why) -> InputError {
            return InputError(file.string() + ":" + std::to_string(number) + ": " + why);
        };
        ScriptAction a;
        if (op == "key") {
            std::string name;
            if (!(words >> name)) throw fail("key needs a key name");
            if (name.starts_with("shift+")) {
                a.mods = GLFW_MOD_SHIFT;
                name = name.substr(6);
            }
            a.op = ScriptOp::Key;
            a.key = key_code(name);
            if (a.key < 0) throw fail("unknown key '" + name + "' (a letter, a digit, [ ] or escape)");
        } else if (op == "drag") {
            a.op = ScriptOp::Drag;
            if (!(words >> a.a >> a.b)) throw fail("drag needs DX DY");
            std::string button;
            if (words >> button) {
                if (button != "right" && button != "left") throw fail("drag: the button is left or right");
                a.right = button == "right";
            }
        } else if (op == "scroll") {
            a.op = ScriptOp::Scroll;
            if (!(words >> a.a)) throw fail("scroll needs STEPS");
        } else if (op == "resize") {
            a.op = ScriptOp::Resize;
            if (!(words >> a.a >> a.b) || a.a < 1 || a.b < 1 || a.a > 8192 || a.b > 8192)
                throw fail("resize needs W H in [1, 8192]");
        } else if (op == "frames") {
            a.op = ScriptOp::Frames;
            if (!(words >> a.a) || a.a < 0) throw fail("frames needs a count >= 0");
        } else if (op == "iconify") a.op = ScriptOp::Iconify;
        else if (op == "restore") a.op = ScriptOp::Restore;
        else if (op == "refined") a.op = ScriptOp::Refined;
        else if (op == "close") a.op = ScriptOp::Close;
        else if (op == "timing") a.op = ScriptOp::Timing;
        else throw fail("unknown action '" + op + "'");
        std::string extra;
        if (words >> extra) throw fail("unexpected '" + extra + "' after " + op);
        actions.push_back(a);
    }
    return actions;
}

} // namespace fg::viewer
