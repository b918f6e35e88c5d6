// `inkview FILE`: the interactive window. GLFW's mouse and key events go to window_controls
// (listed by kWindowKeysHelp); the title shows the frame time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <glm/geometric.hpp>

#include "apps.h"
#include "context_glfw.h"
#include "errors.h"
#include "framebuffer.h"
#include "gl_check.h"
#include "gpu_mesh.h"
#include "loaded_mesh.h"
#include "msaa_limit.h"
#include "pass_outline.h"
#include "png_writer.h"
#include "renderer.h"
#include "window_controls.h"

namespace inkfin {

namespace {

struct WindowState {
    const Options* options = nullptr;
    ViewControls controls;
    bool orbiting = false, panning = false;
    double last_x = 0.0, last_y = 0.0;
    // The window draws only when something changed: llvmpipe would otherwise keep the CPU busy
    // redrawing the same picture.
    bool needs_redraw = true;
};

WindowState& state_of(GLFWwindow* window) {
    return *static_cast<WindowState*>(glfwGetWindowUserPointer(window));
}

void print_settings(const RenderSettings& s) {
    const glm::vec3 l = glm::normalize(s.light);
    std::printf("inkview: view %.0f,%.0f%s fit %.2f alpha %.2f line %.1f px fins %s creases %s "
                "light %.2f,%.2f,%.2f passes %s%s%s%s%s%s\n",
                s.azimuth_deg, s.elevation_deg, s.ortho ? " ortho" : "", s.fit, s.alpha, s.line_width_px,
                fin_mode_name(s.fins), s.crease_angle_deg ? std::to_string(int(*s.crease_angle_deg)).c_str() : "off",
                l.x, l.y, l.z, s.passes.fill ? "fill " : "", s.passes.outline ? "outline " : "",
                s.passes.shadow ? "shadow " : "", s.passes.smooth_silhouette ? "smooth-silhouette " : "", s.passes.marks ? "marks " : "",
                s.passes.hatch ? "hatch" : "");
    std::fflush(stdout);
}

bool control_key_for(int glfw_key, ControlKey& key) {
    switch (glfw_key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: key = ControlKey::quit; return true;
    case GLFW_KEY_1: key = ControlKey::toggle_fill; return true;
    case GLFW_KEY_2: key = ControlKey::toggle_outline; return true;
    case GLFW_KEY_3: key = ControlKey::toggle_shadow; return true;
    case GLFW_KEY_4: key = ControlKey::toggle_smooth_silhouette; return true;
    case GLFW_KEY_5: key = ControlKey::toggle_marks; return true;
    case GLFW_KEY_6: key = ControlKey::toggle_hatch; return true;
    case GLFW_KEY_G: key = ControlKey::toggle_ragged; return true;
    case GLFW_KEY_LEFT_BRACKET: key = ControlKey::alpha_down; return true;
    case GLFW_KEY_RIGHT_BRACKET: key = ControlKey::alpha_up; return true;
    case GLFW_KEY_MINUS: key = ControlKey::line_thinner; return true;
    case GLFW_KEY_EQUAL: key = ControlKey::line_wider; return true;
    case GLFW_KEY_LEFT: key = ControlKey::light_left; return true;
    case GLFW_KEY_RIGHT: key = ControlKey::light_right; return true;
    case GLFW_KEY_UP: key = ControlKey::light_up; return true;
    case GLFW_KEY_DOWN: key = ControlKey::light_down; return true;
    case GLFW_KEY_F: key = ControlKey::next_fin_mode; return true;
    case GLFW_KEY_C: key = ControlKey::toggle_creases; return true;
    case GLFW_KEY_O: key = ControlKey::toggle_ortho; return true;
    case GLFW_KEY_HOME: key = ControlKey::reset_view; return true;
    case GLFW_KEY_S: key = ControlKey::screenshot; return true;
    case GLFW_KEY_R: key = ControlKey::reload; return true;
    case GLFW_KEY_H: key = ControlKey::help; return true;
    default: return false;
    }
}

void on_key(GLFWwindow* window, int glfw_key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    WindowState& st = state_of(window);
    ControlKey key;
    if (!control_key_for(glfw_key, key)) return;
    if (apply_key(st.controls, key, st.options->render)) print_settings(st.controls.settings);
    st.needs_redraw = true;
    if (st.controls.quit) glfwSetWindowShouldClose(window, GLFW_TRUE);
    if (st.controls.help) {
        st.controls.help = false;
        std::printf("%s", kWindowKeysHelp);
        std::fflush(stdout);
    }
}

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
    WindowState& st = state_of(window);
    glfwGetCursorPos(window, &st.last_x, &st.last_y);
    if (button == GLFW_MOUSE_BUTTON_LEFT) st.orbiting = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) st.panning = action == GLFW_PRESS;
}

void on_cursor(GLFWwindow* window, double x, double y) {
    WindowState& st = state_of(window);
    const float dx = float(x - st.last_x), dy = float(y - st.last_y);
    st.last_x = x;
    st.last_y = y;
    st.needs_redraw = st.needs_redraw || st.orbiting || st.panning;
    if (st.orbiting) orbit(st.controls, dx, dy);
    if (st.panning) {
        int width = 1, height = 1;
        glfwGetWindowSize(window, &width, &height);
        pan(st.controls, dx, dy, width, height);
    }
}

void on_scroll(GLFWwindow* window, double, double y_offset) {
    zoom(state_of(window).controls, float(y_offset));
    state_of(window).needs_redraw = true;
}

void on_resize_or_expose(GLFWwindow* window) { state_of(window).needs_redraw = true; }
void on_framebuffer_size(GLFWwindow* window, int, int) { on_resize_or_expose(window); }

std::string next_screenshot_name() {
    for (int i = 0; i < 1000; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "inkview-%03d.png", i);
        if (!std::filesystem::exists(name)) return name;
    }
    return "inkview-999.png";
}

void save_frame(const std::string& path, int width, int height) {
    glReadBuffer(GL_BACK);
    write_png_atomic(path, read_pixels(width, height));
}

}  // namespace

int run_window(const Options& options, Clock::time_point start) {
    LoadedMesh mesh = load_mesh(options.input);  // checked before there is a window
    const std::string title_base = "inkview - " + std::filesystem::path(options.input).filename().string();
    GlfwWindow window(options.render.width, options.render.height, title_base, options.render.msaa);
    require_gl_45();
    require_msaa_supported(options.render.msaa);
    glfwSwapInterval(options.frames > 0 ? 0 : 1);  // --frames runs as fast as it can

    // GL objects live in this scope, inside the window's lifetime.
    Renderer renderer;
    renderer.set_mesh(upload_mesh(mesh));
    mesh = LoadedMesh();  // unmapped once on the GPU: the file may change while we show it

    WindowState state;
    state.options = &options;
    state.controls.settings = options.render;
    if (!options.fins_given) state.controls.settings.fins = default_fin_mode();
    glfwSetWindowUserPointer(window.get(), &state);
    glfwSetKeyCallback(window.get(), on_key);
    glfwSetMouseButtonCallback(window.get(), on_mouse_button);
    glfwSetCursorPosCallback(window.get(), on_cursor);
    glfwSetScrollCallback(window.get(), on_scroll);
    glfwSetFramebufferSizeCallback(window.get(), on_framebuffer_size);
    glfwSetWindowRefreshCallback(window.get(), on_resize_or_expose);
    if (options.frames == 0) {
        std::printf("%s", kWindowKeysHelp);
        print_settings(state.controls.settings);
    }

    int frame = 0;
    double smoothed_ms = 0.0;
    auto last_title = Clock::now();
    const bool run_free = options.frames > 0;  // --frames: draw every iteration, then quit
    while (!glfwWindowShouldClose(window.get())) {
        if (run_free || state.needs_redraw) glfwPollEvents();
        else glfwWaitEvents();
        ViewControls& controls = state.controls;
        if (controls.screenshot || controls.reload) state.needs_redraw = true;
        if (!run_free && !state.needs_redraw) continue;
        state.needs_redraw = false;
        if (controls.reload) {
            controls.reload = false;
            try {
                // Mapped only for the upload; the previous mesh is replaced only when it worked.
                renderer.set_mesh(upload_mesh(load_mesh(options.input)));
                std::printf("inkview: reloaded %s\n", options.input.c_str());
            } catch (const Failure& failure) {
                // Keep showing the last good mesh; the file may be half written by a bake.
                std::fprintf(stderr, "inkview: error: %s: %s (kept the previous mesh)\n",
                             failure.subject().empty() ? options.input.c_str() : failure.subject().c_str(),
                             failure.what());
            }
        }
        int width = 0, height = 0;
        glfwGetFramebufferSize(window.get(), &width, &height);
        if (width <= 0 || height <= 0) {  // minimized
            glfwWaitEvents();
            continue;
        }
        const auto frame_start = Clock::now();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        renderer.draw(controls.settings, width, height, controls.pan);
        glFinish();  // so the title shows the frame's real cost (llvmpipe draws here)
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
        smoothed_ms = frame == 0 ? ms : 0.9 * smoothed_ms + 0.1 * ms;
        if (frame == 0 && options.profile)
            std::fprintf(stderr, "profile: first frame drawn at %.2f ms after start\n",
                         std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        check_gl("drawing a frame");
        ++frame;

        if (controls.screenshot) {
            controls.screenshot = false;
            const std::string name = next_screenshot_name();
            save_frame(name, width, height);
            std::printf("inkview: saved %s\n", name.c_str());
        }
        const bool last_frame = options.frames > 0 && frame >= options.frames;
        if (last_frame && !options.screenshot.empty()) save_frame(options.screenshot, width, height);
        glfwSwapBuffers(window.get());
        if (last_frame) break;

        // At most twice a second, and always after a lone redraw, so the title stays current.
        if (Clock::now() - last_title > std::chrono::milliseconds(500) || !state.needs_redraw) {
            last_title = Clock::now();
            char title[256];
            std::snprintf(title, sizeof title, "%s - %.1f ms/frame (%.0f fps) - %s fins", title_base.c_str(),
                          smoothed_ms, smoothed_ms > 0 ? 1000.0 / smoothed_ms : 0.0, fin_mode_name(controls.settings.fins));
            glfwSetWindowTitle(window.get(), title);
        }
    }
    return kExitOk;
}

}  // namespace inkfin
