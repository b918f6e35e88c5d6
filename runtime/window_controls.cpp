#include "window_controls.h"

#include "settings_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

namespace inkfin {

namespace {

// Turns the camera-space light direction about a camera axis.
glm::vec3 turn(glm::vec3 v, float degrees, glm::vec3 axis) {
    return glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), axis) * glm::vec4(v, 0.0f));
}

FinMode next(FinMode mode) {
    switch (mode) {
    case FinMode::paper: return FinMode::pulled;
    case FinMode::pulled: return FinMode::geometry;
    case FinMode::geometry: break;
    }
    return FinMode::paper;
}

}  // namespace

std::optional<ControlKey> control_key_named(const std::string& name) {
    struct Named {
        const char* name;
        ControlKey key;
    };
    static const Named kKeys[] = {
        {"Esc", ControlKey::quit}, {"Q", ControlKey::quit},
        {"1", ControlKey::toggle_fill}, {"2", ControlKey::toggle_outline},
        {"3", ControlKey::toggle_shadow}, {"4", ControlKey::toggle_smooth_silhouette},
        {"5", ControlKey::toggle_marks}, {"6", ControlKey::toggle_hatch},
        {"G", ControlKey::toggle_ragged}, {"[", ControlKey::alpha_down}, {"]", ControlKey::alpha_up},
        {"-", ControlKey::line_thinner}, {"=", ControlKey::line_wider},
        {"Left", ControlKey::light_left}, {"Right", ControlKey::light_right},
        {"Up", ControlKey::light_up}, {"Down", ControlKey::light_down},
        {"F", ControlKey::next_fin_mode}, {"C", ControlKey::toggle_creases},
        {",", ControlKey::simplify_less}, {".", ControlKey::simplify_more}, {"O", ControlKey::toggle_ortho},
        {"Home", ControlKey::reset_view}, {"S", ControlKey::screenshot}, {"R", ControlKey::reload},
        {"H", ControlKey::help}, {"P", ControlKey::print_settings}, {"Tab", ControlKey::toggle_panel},
        {"Space", ControlKey::toggle_play}, {";", ControlKey::frame_back}, {"'", ControlKey::frame_forward},
        {"K", ControlKey::next_clip},
    };
    std::string wanted = name;
    if (wanted.size() == 1) wanted[0] = char(std::toupper(static_cast<unsigned char>(wanted[0])));
    for (const Named& k : kKeys)
        if (wanted == k.name) return k.key;
    return std::nullopt;
}

std::string window_title(const std::string& file_name, double frame_ms, FinMode fins, const std::string& status) {
    char timing[64];
    std::snprintf(timing, sizeof timing, "%.1f ms/frame (%.0f fps)", frame_ms, frame_ms > 0 ? 1000.0 / frame_ms : 0.0);
    std::string title = "inkview - " + file_name + " - " + timing + " - " + fin_mode_name(fins) + " fins";
    if (!status.empty()) title += " - " + status;
    return title;
}

std::string kept_settings_note(const RenderSettings& failed, const RenderSettings& kept) {
    if (failed.fins != kept.fins) return std::string("kept ") + fin_mode_name(kept.fins) + " fins";
    return "kept the previous settings";
}

bool apply_key(ViewControls& c, ControlKey key, const RenderSettings& start) {
    RenderSettings& s = c.settings;
    switch (key) {
    case ControlKey::quit: c.quit = true; return false;
    case ControlKey::screenshot: c.screenshot = true; return false;
    case ControlKey::reload: c.reload = true; return false;
    case ControlKey::help: c.help = true; return false;
    case ControlKey::print_settings: c.print_settings = true; return false;
    case ControlKey::toggle_panel: c.toggle_panel = true; return false;
    case ControlKey::toggle_play: c.toggle_play = true; return false;
    case ControlKey::next_clip: c.next_clip = true; return false;
    case ControlKey::frame_back: --c.frame_steps; return false;
    case ControlKey::frame_forward: ++c.frame_steps; return false;
    case ControlKey::toggle_fill: s.passes.fill = !s.passes.fill; break;
    case ControlKey::toggle_outline: s.passes.outline = !s.passes.outline; break;
    case ControlKey::toggle_shadow: s.passes.shadow = !s.passes.shadow; break;
    case ControlKey::toggle_smooth_silhouette: s.passes.smooth_silhouette = !s.passes.smooth_silhouette; break;
    case ControlKey::toggle_marks: s.passes.marks = !s.passes.marks; break;
    case ControlKey::toggle_hatch: s.passes.hatch = !s.passes.hatch; break;
    case ControlKey::toggle_ragged:
        s.ragged_amount = s.ragged_amount > 0.0f ? 0.0f
                                                 : (start.ragged_amount > 0.0f ? start.ragged_amount : kDefaultRaggedAmount);
        break;
    // The table's steps and ranges (settings_table.cpp): the keys stop where the options' ranges
    // end (n.l never leaves [-1, 1]; a line never vanishes).
    case ControlKey::alpha_down: step_setting(setting_named("--alpha"), s, -1); break;
    case ControlKey::alpha_up: step_setting(setting_named("--alpha"), s, +1); break;
    case ControlKey::line_thinner: step_setting(setting_named("--line-width"), s, -1); break;
    case ControlKey::line_wider: step_setting(setting_named("--line-width"), s, +1); break;
    // Left/right turn the light about the camera's y axis, up/down about its x axis.
    case ControlKey::light_left: s.light = turn(s.light, -kLightStepDeg, {0, 1, 0}); break;
    case ControlKey::light_right: s.light = turn(s.light, kLightStepDeg, {0, 1, 0}); break;
    case ControlKey::light_up: s.light = turn(s.light, -kLightStepDeg, {1, 0, 0}); break;
    case ControlKey::light_down: s.light = turn(s.light, kLightStepDeg, {1, 0, 0}); break;
    case ControlKey::next_fin_mode: s.fins = next(s.fins); break;
    case ControlKey::toggle_creases: s.creases = !s.creases; break;
    // From the amount drawn (the file's default until a key is pressed), on the 0.1 grid.
    case ControlKey::simplify_less: step_setting(setting_named("--simplify"), s, -1); break;
    case ControlKey::simplify_more: step_setting(setting_named("--simplify"), s, +1); break;
    case ControlKey::toggle_ortho: s.ortho = !s.ortho; break;
    case ControlKey::reset_view:
        s.azimuth_deg = start.azimuth_deg;
        s.elevation_deg = start.elevation_deg;
        s.fit = start.fit;
        s.pan = start.pan;
        break;
    }
    return true;
}

void orbit(ViewControls& c, float dx, float dy) {
    // Dragging right turns the model right: the camera goes the other way round.
    c.settings.azimuth_deg -= dx * kOrbitDegPerPixel;
    c.settings.elevation_deg = std::clamp(c.settings.elevation_deg + dy * kOrbitDegPerPixel, -90.0f, 90.0f);
}

void pan(ViewControls& c, float dx, float dy, int window_width, int window_height) {
    // A pixel is 2 / (fit * shorter side) radii at the target (exactly so under ortho), so the
    // model follows the cursor.
    const float radii_per_pixel = 2.0f / (c.settings.fit * float(std::max(1, std::min(window_width, window_height))));
    c.settings.pan += glm::vec2(-dx, dy) * radii_per_pixel;
}

void zoom(ViewControls& c, float wheel_steps) {
    c.settings.fit = std::clamp(c.settings.fit * std::pow(kZoomPerWheelStep, wheel_steps), 0.01f, 100.0f);
}

}  // namespace inkfin
