// What the window's mouse and keys do to the settings, apart from GLFW and GL, so it can be
// tested without a display (tests/render/window_controls_test.cpp). window_app.cpp forwards
// GLFW's events here.
#pragma once

#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "options.h"

namespace inkfin {

// Keys the window understands, named by what they do (GLFW key codes are mapped in window_app).
enum class ControlKey {
    quit, toggle_fill, toggle_outline, toggle_shadow, toggle_smooth_silhouette, toggle_marks, toggle_hatch, toggle_ragged, alpha_down, alpha_up, line_thinner, line_wider,
    light_left, light_right, light_up, light_down, next_fin_mode, toggle_creases, simplify_less, simplify_more,
    toggle_ortho, reset_view, screenshot, reload, help, print_settings, toggle_panel,
    toggle_play, frame_back, frame_forward, next_clip,
};

struct ViewControls {
    RenderSettings settings;
    // Requests, cleared by the caller.
    bool quit = false, screenshot = false, reload = false, help = false, print_settings = false, toggle_panel = false;
    // The clip's playback (animated files): a pause or play, frames stepped, the next clip.
    bool toggle_play = false, next_clip = false;
    int frame_steps = 0;
};

constexpr float kOrbitDegPerPixel = 0.4f;
constexpr float kZoomPerWheelStep = 1.1f;
constexpr float kLightStepDeg = 10.0f;
constexpr float kDefaultRaggedAmount = 0.25f;  // G when the command line left --ragged off

// The key a name stands for, as kWindowKeysHelp writes it: a printable key's character ("F" or
// "f", "1", "[", "-", "="), or "Esc", "Tab", "Home", "Left", "Right", "Up", "Down". GLFW's key codes
// (printable ones are their ASCII character) and the test-only key script both map through it.
std::optional<ControlKey> control_key_named(const std::string& name);

// The window's title: the file, the frame time, the fin mode and, while there is one, the status
// (the last error or event, e.g. a failed fin switch), which is the window's one status line.
std::string window_title(const std::string& file_name, double frame_ms, FinMode fins, const std::string& status);

// What a frame that failed with `failed` went back to, for the error line: "kept pulled fins"
// when the fin mode is what changed, else "kept the previous settings".
std::string kept_settings_note(const RenderSettings& failed, const RenderSettings& kept);

// `start` is the command line's settings: Home returns to its view, C uses its crease angle.
// Returns whether the picture's settings changed.
bool apply_key(ViewControls& controls, ControlKey key, const RenderSettings& start);
// Mouse drags in window pixels (x right, y down), for a window of the given size.
void orbit(ViewControls& controls, float dx, float dy);
void pan(ViewControls& controls, float dx, float dy, int window_width, int window_height);
void zoom(ViewControls& controls, float wheel_steps);

}  // namespace inkfin
