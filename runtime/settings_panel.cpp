#include "settings_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "fail.h"
#include "settings_table.h"

namespace inkfin {

namespace {

constexpr float kPanelWidth = 320.0f;  // pixels; the picture stays visible beside it
constexpr float kPanelMargin = 8.0f;

// A number the panel moved (or a typed one, ctrl+click) brought into the row's range: a slider's
// span may be narrower than the range, typing may go past it.
float into_range(const NumberRange& range, float value) {
    double v = std::clamp(double(value), range.low, range.high);
    if (range.open_low && v <= range.low) v = std::nextafter(float(range.low), float(range.high));
    if (range.open_high && v >= range.high) v = std::nextafter(float(range.high), float(range.low));
    return float(v);
}

// The light as two angles in camera space: azimuth about +y from +z toward +x, elevation toward +y.
glm::vec2 light_angles(glm::vec3 light) {
    const glm::vec3 l = glm::normalize(light);
    return {glm::degrees(std::atan2(l.x, l.z)), glm::degrees(std::asin(std::clamp(l.y, -1.0f, 1.0f)))};
}

glm::vec3 light_from_angles(glm::vec2 degrees) {
    const float az = glm::radians(degrees.x), el = glm::radians(degrees.y);
    return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

struct PassBox {
    const char* name;
    bool PassSelection::*on;
    const char* key;
};
constexpr PassBox kPassBoxes[] = {
    {"fill", &PassSelection::fill, "1"},       {"outline", &PassSelection::outline, "2"},
    {"shadow", &PassSelection::shadow, "3"},   {"smooth-silhouette", &PassSelection::smooth_silhouette, "4"},
    {"marks", &PassSelection::marks, "5"},     {"hatch", &PassSelection::hatch, "6"},
};

// Hover text: the option that does the same, and its help.
void explain(const Setting& row) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s %s\n%s", row.flag, row.value_name, row.help);
}

}  // namespace

SettingsPanel::SettingsPanel(GLFWwindow* window, bool shown) : shown_(shown) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the user's folder: the window remembers nothing
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    software_renderer_ = renderer && (std::strstr(renderer, "llvmpipe") || std::strstr(renderer, "softpipe"));
    if (!ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true) || !ImGui_ImplOpenGL3_Init("#version 450 core"))
        throw Failure(kExitInternal, "", "the settings panel (Dear ImGui) could not start");
}

SettingsPanel::~SettingsPanel() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool SettingsPanel::wants_mouse() const { return shown_ && ImGui::GetIO().WantCaptureMouse; }
bool SettingsPanel::wants_keyboard() const { return shown_ && ImGui::GetIO().WantCaptureKeyboard; }
bool SettingsPanel::busy() const {
    return shown_ && (ImGui::IsAnyItemActive() || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopup));
}

void SettingsPanel::click(const std::string& id) {
    if (centers_.find(id) == centers_.end())
        throw Failure(kExitUsage, "", "INKFIN_TEST_KEYS: the panel shows no widget '" + id + "' (folded, or scrolled out of sight)");
    click_id_ = id;
    click_frame_ = 0;
}

void SettingsPanel::feed_click() {
    if (click_frame_ < 0) return;
    // Where the widget was in the last layout, looked up at every step: a line above it that
    // came or went since the click was asked for (a pass's figures) moves it.
    const auto found = centers_.find(click_id_);
    if (found == centers_.end()) {
        click_frame_ = -1;  // gone from the panel (a section folded): the click is dropped
        return;
    }
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(found->second.first, found->second.second);
    io.MouseDown[0] = click_frame_ == 1;
    for (int i = 1; i < 5; ++i) io.MouseDown[i] = false;
    click_frame_ = click_frame_ == 2 ? -1 : click_frame_ + 1;
}

void SettingsPanel::remember(const std::string& id) {
    // The widget's frame (a slider's bar, a box's square) begins at the cursor it was laid out
    // at; a click at its middle hits it (a slider's middle is the middle of its span).
    const float h = ImGui::GetFrameHeight();
    const ImVec2 middle(widget_x_ + widget_w_ * 0.5f, widget_y_ + h * 0.5f);
    // Only where a click lands on it: its middle in the panel's visible part and on the window.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    if (!ImGui::IsRectVisible(ImVec2(middle.x - 1, middle.y - 1), ImVec2(middle.x + 1, middle.y + 1)) || middle.y >= display.y ||
        middle.x >= display.x)
        return;
    centers_[id] = {middle.x, middle.y};
}

bool SettingsPanel::widget(const Setting& row, RenderSettings& s, const ModelInfo& model) {
    bool changed = false;
    auto begin = [&](float width) {
        const ImVec2 at = ImGui::GetCursorScreenPos();
        widget_x_ = at.x;
        widget_y_ = at.y;
        widget_w_ = width;
    };
    auto slider_begin = [&] { begin(ImGui::CalcItemWidth()); };
    auto box_begin = [&] { begin(ImGui::GetFrameHeight()); };
    switch (row.widget) {
    case Widget::none: return false;
    case Widget::slider: {
        const std::optional<float> value = row.get(s);
        // An optional number (the crease angle) is off until its box is ticked; simplification
        // shows the file's default and is only live on files that have smoothed normals.
        const bool needs_levels = std::string(row.flag) == "--simplify";
        if (needs_levels && model.simplify_levels == 0) {
            ImGui::TextDisabled("%s: bake with --simplify", row.label);
            return false;
        }
        if (row.unset_text && !needs_levels) {
            bool on = value.has_value();
            box_begin();
            if (ImGui::Checkbox((std::string("##on") + row.flag).c_str(), &on)) {
                row.set(s, on ? std::optional<float>(row.unset_value) : std::nullopt);
                changed = true;
            }
            remember(std::string(row.flag) + ":on");
            explain(row);
            ImGui::SameLine();
            if (!on) {
                ImGui::TextDisabled("%s: %s", row.label, row.unset_text);
                return changed;
            }
        }
        float v = row.get(s).value_or(row.unset_value);
        slider_begin();
        const ImGuiSliderFlags flags = row.log_slider ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
        if (ImGui::SliderFloat(row.label, &v, row.slider_low, row.slider_high, "%.3f", flags)) {
            row.set(s, into_range(row.range, v));
            changed = true;
        }
        remember(row.flag);
        explain(row);
        return changed;
    }
    case Widget::checkbox: {
        bool on = row.kind == SettingKind::flag ? *row.get(s) != 0.0f : row.format(s) == row.choices[0];
        box_begin();
        if (ImGui::Checkbox(row.label, &on)) {
            if (row.kind == SettingKind::flag) row.set(s, on ? 1.0f : 0.0f);
            else row.parse(row.choices[on ? 0 : 1], s);
            changed = true;
        }
        remember(row.flag);
        explain(row);
        return changed;
    }
    case Widget::combo: {
        const std::string current = row.format(s);
        slider_begin();
        if (ImGui::BeginCombo(row.label, current.c_str())) {
            for (const char* choice : row.choices) {
                if (ImGui::Selectable(choice, current == choice) && current != choice) {
                    row.parse(choice, s);
                    changed = true;
                }
            }
            ImGui::EndCombo();
        }
        remember(row.flag);
        explain(row);
        return changed;
    }
    case Widget::color: {
        float rgb[3] = {s.background.r, s.background.g, s.background.b};
        slider_begin();
        if (ImGui::ColorEdit3(row.label, rgb)) {
            // What the option can say (8 bits a channel), so the printed command draws this.
            RenderSettings probe = s;
            probe.background = glm::vec3(rgb[0], rgb[1], rgb[2]);
            row.parse(row.format(probe), s);
            changed = true;
        }
        remember(row.flag);
        explain(row);
        return changed;
    }
    case Widget::passes: {
        ImGui::TextUnformatted("passes (keys 1 to 6)");
        for (const PassBox& p : kPassBoxes) {
            const bool unavailable = (p.on == &PassSelection::hatch && !model.has_field) ||
                                     (p.on == &PassSelection::marks && !model.has_marks);
            bool on = s.passes.*p.on;
            box_begin();
            if (unavailable) ImGui::BeginDisabled();
            if (ImGui::Checkbox(p.name, &on)) {
                PassSelection passes = s.passes;
                passes.*p.on = on;
                // The rule --passes keeps: something is drawn.
                if (passes.fill || passes.any_line()) {
                    s.passes = passes;
                    changed = true;
                }
            }
            if (unavailable) ImGui::EndDisabled();
            remember(std::string("--passes:") + p.name);
            explain(row);
        }
        return changed;
    }
    case Widget::light: {
        glm::vec2 angles = light_angles(s.light);
        slider_begin();
        bool moved = ImGui::SliderFloat("light azimuth", &angles.x, -180.0f, 180.0f, "%.1f deg");
        remember("--light:azimuth");
        explain(row);
        slider_begin();
        moved = ImGui::SliderFloat("light elevation", &angles.y, -90.0f, 90.0f, "%.1f deg", ImGuiSliderFlags_AlwaysClamp) ||
                moved;
        remember("--light:elevation");
        explain(row);
        if (moved) s.light = light_from_angles(angles);
        return moved;
    }
    case Widget::view: {
        slider_begin();
        float az = std::remainder(s.azimuth_deg, 360.0f);
        if (ImGui::SliderFloat("azimuth", &az, -180.0f, 180.0f, "%.1f deg")) {
            s.azimuth_deg = az;
            changed = true;
        }
        remember("--view:azimuth");
        explain(row);
        slider_begin();
        // AlwaysClamp: a typed value (ctrl+click) stays within --view's -90..90 too.
        changed = ImGui::SliderFloat("elevation", &s.elevation_deg, -90.0f, 90.0f, "%.1f deg", ImGuiSliderFlags_AlwaysClamp) ||
                  changed;
        remember("--view:elevation");
        explain(row);
        return changed;
    }
    case Widget::pan: {
        float pan[2] = {s.pan.x, s.pan.y};
        slider_begin();
        if (ImGui::DragFloat2(row.label, pan, 0.005f, -10.0f, 10.0f, "%.3f")) {
            s.pan = glm::vec2(pan[0], pan[1]);
            changed = true;
        }
        remember(row.flag);
        explain(row);
        return changed;
    }
    case Widget::clip: {
        if (model.clips.empty()) {
            ImGui::TextDisabled("a still file: no clips");
            return false;
        }
        const int current = s.clip;
        slider_begin();
        const char* shown = current >= 0 ? model.clips[size_t(current)].name.c_str() : "rest pose";
        if (ImGui::BeginCombo(row.label, shown)) {
            for (size_t c = 0; c < model.clips.size(); ++c) {
                if (ImGui::Selectable(model.clips[c].name.c_str(), int(c) == current) && int(c) != current) {
                    s.clip = int(c);
                    s.clip_text = model.clips[c].name;
                    s.time = 0.0;
                    changed = true;
                }
            }
            ImGui::EndCombo();
        }
        remember(row.flag);
        explain(row);
        if (s.clip >= 0) {
            float t = float(s.time);
            slider_begin();
            if (ImGui::SliderFloat("time", &t, 0.0f, float(model.clips[size_t(s.clip)].duration), "%.2f s")) {
                s.time = double(t);
                changed = true;
            }
            remember("--time");
            if (ImGui::Button(playing_ ? "pause (Space)" : "play (Space)") && requests_) requests_->toggle_play = true;
            remember("--clip:play");
        }
        return changed;
    }
    case Widget::ragged: {
        float amount = s.ragged_amount, scale = s.ragged_scale;
        slider_begin();
        if (ImGui::SliderFloat("ragged amount", &amount, 0.0f, float(kRaggedAmountRange.high), "%.3f")) {
            s.ragged_amount = into_range(kRaggedAmountRange, amount);
            changed = true;
        }
        remember("--ragged:amount");
        explain(row);
        slider_begin();
        if (ImGui::SliderFloat("ragged scale", &scale, 0.01f, 1.0f, "%.3f", ImGuiSliderFlags_Logarithmic)) {
            s.ragged_scale = into_range(kRaggedScaleRange, scale);
            changed = true;
        }
        remember("--ragged:scale");
        explain(row);
        return changed;
    }
    }
    return false;
}

bool SettingsPanel::layout(RenderSettings& settings, const PanelInfo& info, PanelRequests& requests) {
    if (!measured_) {
        // ImGui sizes a window on its first frame and shows it from the second: that first frame
        // is laid out here and thrown away, so the window's first frame (a --screenshot) has it.
        measured_ = true;
        RenderSettings unchanged = settings;
        PanelRequests ignored;
        lay_out(unchanged, info, ignored);
    }
    return lay_out(settings, info, requests);
}

bool SettingsPanel::lay_out(RenderSettings& settings, const PanelInfo& info, PanelRequests& requests) {
    requests_ = &requests;
    playing_ = info.playing;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    feed_click();
    centers_.clear();  // this layout's widgets only
    ImGui::NewFrame();
    bool changed = false;
    if (shown_) {
        ImGui::SetNextWindowPos(ImVec2(kPanelMargin, kPanelMargin), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2(kPanelWidth, 0.0f), ImGuiCond_Always);
        ImGui::SetNextWindowSizeConstraints(ImVec2(kPanelWidth, 0.0f),
                                            ImVec2(kPanelWidth, ImGui::GetIO().DisplaySize.y - 2.0f * kPanelMargin));
        ImGui::Begin("inkview", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings);
        ImGui::PushItemWidth(kPanelWidth * 0.5f);
        ImGui::Text("%s", info.file_name.c_str());
        ImGui::Text("%u triangles, %u edges, %u vertices", info.model.triangles, info.model.edges, info.model.vertices);
        ImGui::Text("%.1f ms a frame (%.0f fps)", info.frame_ms, info.frame_ms > 0 ? 1000.0 / info.frame_ms : 0.0);
        if (ImGui::TreeNodeEx("GPU time per pass", ImGuiTreeNodeFlags_DefaultOpen)) {
            // A software renderer (llvmpipe) runs most of a frame at its end: its per-pass times are
            // rough, the frame time above is the figure.
            if (software_renderer_) ImGui::TextDisabled("(a software renderer: rough)");
            for (const PassTime& t : info.pass_times) ImGui::Text("%-18s %7.2f ms", t.pass.c_str(), t.ms);
            ImGui::TreePop();
        }
        if (settings.passes.shadow || settings.passes.smooth_silhouette)
            ImGui::Text("%u stroke segments", info.stroke_segments);
        else
            ImGui::TextDisabled("no stroke segments (shadow, smooth-silhouette off)");
        if (!info.status.empty()) ImGui::TextWrapped("%s", info.status.c_str());
        const char* group = nullptr;
        bool open = false;
        for (const Setting& row : settings_table()) {
            if (row.widget == Widget::none) continue;
            if (!group || std::string(group) != row.group) {
                group = row.group;
                // The look open, the framing and paper folded: the picture stays in sight.
                const bool look = std::string(group) == "Look";
                open = ImGui::CollapsingHeader(group, look ? ImGuiTreeNodeFlags_DefaultOpen : ImGuiTreeNodeFlags_None);
            }
            if (open) changed = widget(row, settings, info.model) || changed;
        }
        ImGui::Separator();
        requests.save_png = ImGui::Button("save PNG (S)");
        ImGui::SameLine();
        requests.reload = ImGui::Button("reload (R)");
        ImGui::SameLine();
        requests.reset_view = ImGui::Button("view (Home)");
        requests.print_settings = ImGui::Button("print the command line (P)");
        ImGui::TextDisabled("Tab hides this panel");
        ImGui::PopItemWidth();
        ImGui::End();
    }
    ImGui::Render();
    return changed;
}

void SettingsPanel::render() {
    if (shown_) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace inkfin
