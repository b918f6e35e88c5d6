// The window's settings panel (Dear ImGui): a widget for every row of the settings table
// (settings_table.h) that has one, the model's counts and the frame time, and buttons for what
// the keys do (save, reload, print the command line). Tab shows and hides it; while it wants the
// mouse or the keyboard, the window's own controls leave them to it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "options.h"
#include "pass_timer.h"

struct GLFWwindow;

namespace inkfin {

// What the panel shows besides the settings.
struct PanelInfo {
    std::string file_name;
    ModelInfo model;
    double frame_ms = 0.0;
    std::vector<PassTime> pass_times;  // the GPU's time of each pass in the last frame
    uint32_t stroke_segments = 0;      // the shadow and silhouette strokes' segments drawn
    std::string status;  // the window's status line, if any
    bool playing = false;  // the clip plays (animated files)
};

// What the user asked for with the panel's buttons.
struct PanelRequests {
    bool save_png = false, reload = false, print_settings = false, reset_view = false;
    bool toggle_play = false;  // the clip's play / pause button
};

class SettingsPanel {
public:
    // Takes over GLFW's input callbacks for ImGui and chains to those installed before: install
    // the window's own first. Remembers nothing between runs (no imgui.ini).
    explicit SettingsPanel(GLFWwindow* window, bool shown);
    ~SettingsPanel();
    SettingsPanel(const SettingsPanel&) = delete;
    SettingsPanel& operator=(const SettingsPanel&) = delete;

    bool shown() const { return shown_; }
    void toggle() { shown_ = !shown_; }
    // Whether the window's controls should leave the mouse or the keys alone this frame.
    bool wants_mouse() const;
    bool wants_keyboard() const;
    // A slider held or a menu open: the panel needs frames even without events.
    bool busy() const;

    // Lays the panel out over `settings` (changed in place) and returns whether they changed;
    // `requests` gets the buttons pressed. Call once a frame, after the picture is drawn, then
    // render().
    bool layout(RenderSettings& settings, const PanelInfo& info, PanelRequests& requests);
    // Draws the panel over the bound framebuffer (GL state is restored afterwards).
    void render();

    // Test seam (INKFIN_TEST_KEYS click:ID): a left click at the middle of the widget ID (a
    // setting's flag, "--passes:shadow" for one pass's box), fed to ImGui as the mouse over the
    // next three frames (move, press, release), so it goes through the widget's own code.
    // Throws Failure when the panel has not shown a widget of that ID.
    void click(const std::string& id);
    bool clicking() const { return click_frame_ >= 0; }

private:
    bool lay_out(RenderSettings& settings, const PanelInfo& info, PanelRequests& requests);
    void feed_click();  // between the backend's frame and ImGui's: the scripted mouse
    void remember(const std::string& id);  // the last widget's rectangle, for click()
    bool widget(const struct Setting& row, RenderSettings& settings, const ModelInfo& model);

    PanelRequests* requests_ = nullptr;  // the layout's, while it runs
    bool playing_ = false;               // the layout's PanelInfo::playing
    bool shown_ = true;
    bool measured_ = false;
    bool software_renderer_ = false;  // llvmpipe: the per-pass times are rough  // the first, unseen frame ImGui sizes its windows in has been laid out
    std::map<std::string, std::pair<float, float>> centers_;  // widget ID to its middle, window pixels
    float widget_x_ = 0.0f, widget_y_ = 0.0f, widget_w_ = 0.0f;  // the next widget's frame (remember())
    int click_frame_ = -1;  // -1: no click; 0, 1, 2: move, press, release
    std::string click_id_;  // the widget being clicked
};

}  // namespace inkfin
