#pragma once
// `furgather view --script FILE`: input for a run without a person, one action a line, '#'
// starts a comment. Each action goes through the same handlers as the real GLFW callbacks
// (keys, mouse drags, the wheel) or calls GLFW itself (resize, iconify, close), so a script
// exercises the window the way a person does:
//   key [shift+]K        press K: a letter, a digit, [ ] or escape
//   drag DX DY [right]   move the mouse DX, DY pixels with the left (or right) button held
//   scroll STEPS         the wheel, positive zooms in
//   resize W H           glfwSetWindowSize
//   iconify | restore    glfwIconifyWindow / glfwRestoreWindow
//   refined              wait until the view is rendered at the full settings and shown
//   frames N             let N loop iterations pass
//   close                as if the window's close button was pressed
//   timing               from here on, print the time from each key to the first image shown
//                        after it on stderr (a benchmark of the settings keys, docs/viewer.md)
#include <filesystem>
#include <vector>

namespace fg::viewer {

enum class ScriptOp { Key, Drag, Scroll, Resize, Iconify, Restore, Refined, Frames, Close, Timing };

struct ScriptAction {
    ScriptOp op = ScriptOp::Frames;
    int key = 0, mods = 0; // Key: GLFW's codes
    bool right = false;    // Drag: the right button
    double a = 0, b = 0;   // Drag: dx, dy; Scroll: steps; Resize: w, h; Frames: n
};

// Throws fg::InputError "FILE:LINE: ..." for anything it does not understand.
std::vector<ScriptAction> load_script(const std::filesystem::path& file);

} // namespace fg::viewer
