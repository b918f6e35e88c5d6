// `inkview FILE`: the interactive window. GLFW's mouse and key events go to window_controls
// (listed by kWindowKeysHelp); the title shows the frame time and the status line.
//
// Nothing the user can do from the window ends it with an error: a frame that fails (a fin mode
// or pass beyond this GL, an allocation the driver refuses) goes back to the last settings that
// drew, a reload that fails (a broken, damaged or vanished file) keeps the mesh that is shown, a
// screenshot that cannot be written is skipped; each says so in one line on stderr and in the
// title. Only the start (nothing drawn yet to go back to) exits as the headless path does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "apps.h"
#include "context_glfw.h"
#include "fail.h"
#include "framebuffer.h"
#include "gl_check.h"
#include "msaa_limit.h"
#include "pass_outline.h"
#include "png_writer.h"
#include "render_internals.h"
#include "view_camera.h"
#include "drop_bake.h"
#include "file_watch.h"
#include "settings_panel.h"
#include "settings_table.h"
#include "clip_choice.h"
#include "clip_playback.h"
#include "window_controls.h"

namespace inkfin {

namespace {

// How long the title shows a status before it goes back to the frame time alone.
constexpr auto kStatusShown = std::chrono::seconds(15);
// --watch: how often an idle window looks at the file (a stat call: nothing to it).
constexpr double kWatchPollSeconds = 0.25;
// How often the window looks at a dropped model's bake while it runs.
constexpr double kDropPollSeconds = 0.05;

struct WindowState {
    const Options* options = nullptr;
    ViewControls controls;
    bool orbiting = false, panning = false;
    double last_x = 0.0, last_y = 0.0;
    // The window draws only when something changed: llvmpipe would otherwise keep the CPU busy
    // redrawing the same picture.
    bool needs_redraw = true;
    std::string status;        // in the title until kStatusShown has passed (see report())
    Clock::time_point status_since;
    bool title_stale = true;   // the title must be set again (status came or went)
    std::string shown;         // the file drawn: the command line's, or one dropped on the window
    std::string dropped;       // a file dropped since the last frame, until it is taken
    std::string watched;       // --watch: the file shown, or the model a dropped one was baked from
    SettingsPanel* panel = nullptr;  // the settings panel (made after the window's own callbacks)
    std::optional<ClipPlayback> playback;  // the clip's clock (a still file's never plays)
    Clock::time_point started = Clock::now();
    bool test_run = false;  // INKFIN_TEST_KEYS: the clip steps a frame at a time (ClipPlayback)
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

WindowState& state_of(GLFWwindow* window) {
    return *static_cast<WindowState*>(glfwGetWindowUserPointer(window));
}

// The headless command line that draws what the window shows (P, the panel's button, and
// --print-settings when the window closes): the window's size, and every setting not its default.
void print_command(GLFWwindow* window, const WindowState& st) {
    RenderSettings shown = st.controls.settings;
    glfwGetFramebufferSize(window, &shown.width, &shown.height);
    const std::string output = std::filesystem::path(st.shown).stem().string() + ".png";
    std::printf("%s\n", print_settings_command(st.shown, output, shown, st.options->ignore_hashes).c_str());
    std::fflush(stdout);
}

// GLFW's code for a key, by the name window_controls knows it by (printable keys are their
// ASCII character in GLFW).
std::optional<ControlKey> control_key_for(int glfw_key) {
    switch (glfw_key) {
    case GLFW_KEY_ESCAPE: return control_key_named("Esc");
    case GLFW_KEY_TAB: return control_key_named("Tab");
    case GLFW_KEY_SPACE: return control_key_named("Space");
    case GLFW_KEY_HOME: return control_key_named("Home");
    case GLFW_KEY_LEFT: return control_key_named("Left");
    case GLFW_KEY_RIGHT: return control_key_named("Right");
    case GLFW_KEY_UP: return control_key_named("Up");
    case GLFW_KEY_DOWN: return control_key_named("Down");
    default: break;
    }
    if (glfw_key < 32 || glfw_key > 126) return std::nullopt;
    return control_key_named(std::string(1, char(glfw_key)));
}

// One line on stderr, `inkview: error: FILE: WHAT; NOTE`, and the same in the title: what the
// window says instead of dying.
void report(WindowState& st, const std::string& subject, const std::string& what, const std::string& note) {
    const std::string line = what + (note.empty() ? "" : "; " + note);
    fail(kExitOk, subject, line);  // the window goes on: nothing to exit with
    std::fflush(stderr);
    st.status = "error: " + line;
    st.status_since = Clock::now();
    st.title_stale = true;
}

void report(WindowState& st, const Failure& failure, const std::string& note) {
    report(st, failure.subject().empty() ? st.shown : failure.subject(), failure.what(), note);
}

void press(GLFWwindow* window, WindowState& st, ControlKey key) {
    apply_key(st.controls, key, st.options->render);
    st.needs_redraw = true;
    if (st.controls.quit) glfwSetWindowShouldClose(window, GLFW_TRUE);
    if (st.controls.print_settings) {
        st.controls.print_settings = false;
        print_command(window, st);
    }
    if (st.controls.toggle_panel) {
        st.controls.toggle_panel = false;
        if (st.panel) st.panel->toggle();
    }
    ViewControls& c = st.controls;
    if (st.playback && (c.toggle_play || c.next_clip || c.frame_steps != 0)) {
        if (c.toggle_play) st.playback->toggle(seconds_since(st.started));
        if (c.next_clip) st.playback->next_clip();
        st.playback->step(c.frame_steps);
        st.title_stale = true;
    }
    c.toggle_play = c.next_clip = false;
    c.frame_steps = 0;
    if (st.controls.help) {
        st.controls.help = false;
        std::printf("%s", kWindowKeysHelp);
        std::fflush(stdout);
    }
}

// The panel's (when shown) is every event first: it needs a frame to answer even those it does not
// take (a hover, a release), and those it takes do not reach the picture's controls.
bool panel_takes(WindowState& st, bool mouse) {
    if (!st.panel || !st.panel->shown()) return false;
    st.needs_redraw = true;
    return mouse ? st.panel->wants_mouse() : st.panel->wants_keyboard();
}

void on_key(GLFWwindow* window, int glfw_key, int, int action, int) {
    if (panel_takes(state_of(window), false)) return;
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    if (const std::optional<ControlKey> key = control_key_for(glfw_key)) press(window, state_of(window), *key);
}

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
    WindowState& st = state_of(window);
    glfwGetCursorPos(window, &st.last_x, &st.last_y);
    // A press on the panel is the panel's; a release always ends a drag begun on the picture.
    if (action == GLFW_PRESS && panel_takes(st, true)) return;
    if (button == GLFW_MOUSE_BUTTON_LEFT) st.orbiting = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) st.panning = action == GLFW_PRESS;
}

void on_cursor(GLFWwindow* window, double x, double y) {
    WindowState& st = state_of(window);
    const float dx = float(x - st.last_x), dy = float(y - st.last_y);
    st.last_x = x;
    st.last_y = y;
    panel_takes(st, true);  // hover highlights need a frame; a drag on the picture goes on regardless
    st.needs_redraw = st.needs_redraw || st.orbiting || st.panning;
    if (st.orbiting) orbit(st.controls, dx, dy);
    if (st.panning) {
        int width = 1, height = 1;
        glfwGetWindowSize(window, &width, &height);
        pan(st.controls, dx, dy, width, height);
    }
}

void on_scroll(GLFWwindow* window, double, double y_offset) {
    if (panel_takes(state_of(window), true)) return;
    zoom(state_of(window).controls, float(y_offset));
    state_of(window).needs_redraw = true;
}

void on_resize_or_expose(GLFWwindow* window) { state_of(window).needs_redraw = true; }

void on_drop(GLFWwindow* window, int count, const char** paths) {
    if (count < 1) return;
    WindowState& st = state_of(window);
    st.dropped = paths[0];  // one model at a time: the first
    st.needs_redraw = true;
}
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

// Test seam: INKFIN_TEST_KEYS="F F R" presses these keys (names as control_key_named() takes
// them), one after each drawn frame, and the frame after the last one is the window's last (it
// is saved with --screenshot; give --frames a high count, since --screenshot alone means one
// frame). Two more words let a test change the file at a known moment: `touch:PATH` creates
// PATH, `wait:PATH` waits (up to 60 s) until PATH exists; `drop:PATH` drops PATH on the window;
// `click:ID` clicks the panel's widget ID (SettingsPanel::click: through ImGui, over 3 frames).
// The window tests drive the viewer so.
class TestKeys {
public:
    TestKeys() {
        const char* script = std::getenv("INKFIN_TEST_KEYS");
        if (!script) return;
        active_ = true;
        std::istringstream words(script);
        for (std::string word; words >> word;) {
            if (word.rfind("touch:", 0) != 0 && word.rfind("wait:", 0) != 0 && word.rfind("drop:", 0) != 0 &&
                word.rfind("click:", 0) != 0 && !control_key_named(word))
                throw Failure(kExitUsage, "", "INKFIN_TEST_KEYS: unknown key '" + word + "'");
            words_.push_back(word);
        }
    }
    bool active() const { return active_; }
    bool finished(const WindowState& st) const {
        return active_ && next_ == words_.size() && !(st.panel && st.panel->clicking());
    }

    // After a drawn frame: the script up to and including its next key (or click).
    void after_frame(GLFWwindow* window, WindowState& st) {
        if (st.panel && st.panel->clicking()) {  // the click's frames come first
            st.needs_redraw = true;
            return;
        }
        while (next_ < words_.size()) {
            const std::string& word = words_[next_++];
            if (word.rfind("touch:", 0) == 0) {
                std::FILE* file = std::fopen(word.c_str() + 6, "w");
                if (!file) throw Failure(kExitIo, word.substr(6), "INKFIN_TEST_KEYS: cannot create it");
                std::fclose(file);
            } else if (word.rfind("drop:", 0) == 0) {
                st.dropped = word.substr(5);
            } else if (word.rfind("click:", 0) == 0) {
                if (!st.panel) throw Failure(kExitUsage, "", "INKFIN_TEST_KEYS: click with no panel (--panel off)");
                st.panel->click(word.substr(6));
                st.needs_redraw = true;
                return;
            } else if (word.rfind("wait:", 0) == 0) {
                const auto until = Clock::now() + std::chrono::seconds(60);
                while (!std::filesystem::exists(word.substr(5))) {
                    if (Clock::now() > until) throw Failure(kExitInternal, word.substr(5), "INKFIN_TEST_KEYS: waited 60 s");
                    glfwPollEvents();
                    std::this_thread::sleep_for(std::chrono::milliseconds(10));
                }
            } else {
                press(window, st, *control_key_named(word));
                return;
            }
        }
    }

private:
    bool active_ = false;
    std::vector<std::string> words_;
    size_t next_ = 0;
};

// The frame's state the window can go back to when a frame fails.
struct LastGood {
    bool drawn = false;              // no frame drawn yet: a failure then ends the program
    RenderSettings settings;         // of the last frame that drew
    std::optional<Renderer> replaced; // what a reload replaced, until the new one has drawn
    int failures_in_a_row = 0;
};

// Draws a frame; on a Failure (GL beyond its limits, out of memory) goes back one step, says so
// and returns false, so that the caller draws again: first to the mesh a reload replaced, then
// to the last settings that drew. A failure with nothing left to go back to is thrown.
bool draw_or_go_back(Renderer& renderer, WindowState& st, LastGood& good, int width, int height) {
    ViewControls& controls = st.controls;
    std::optional<Failure> failed;
    try {
        renderer.resize(width, height);
        renderer.draw(controls.settings,
                      matrices_of(view_camera(controls.settings, renderer.info(), width, height)));
        glFinish();  // so the title shows the frame's real cost (llvmpipe draws here)
        check_gl("drawing a frame");
    } catch (const Failure& failure) {
        failed = failure;
    } catch (const std::bad_alloc&) {
        failed = Failure(kExitInternal, "", "out of memory");
    }
    if (failed) {
        if (!good.drawn || good.failures_in_a_row >= 2) throw *failed;
        ++good.failures_in_a_row;
        if (good.replaced) {
            renderer = std::move(*good.replaced);  // the reloaded mesh that failed goes
            good.replaced.reset();
            report(st, *failed, "kept the previous mesh");
        } else {
            report(st, *failed, kept_settings_note(controls.settings, good.settings));
            controls.settings = good.settings;
        }
        st.needs_redraw = true;
        return false;
    }
    good.drawn = true;
    good.settings = controls.settings;
    good.replaced.reset();  // the reloaded mesh drew: the old one's GPU memory goes
    good.failures_in_a_row = 0;
    return true;
}

// R: the file again, checked as at the start (hashes too). The previous mesh stays until the
// new one has drawn a frame; a file that cannot be loaded leaves everything as it was.
void reload(Renderer& renderer, WindowState& st, LastGood& good, const std::string& path) {
    const Options& options = *st.options;
    try {
        // Mapped only for the upload; the mesh shown is replaced only when it worked.
        Model model = Model::open(path, !options.ignore_hashes);
        Renderer fresh(model);  // uploaded, and the file unmapped again
        Renderer previous = std::exchange(renderer, std::move(fresh));
        if (!good.replaced) good.replaced = std::move(previous);  // the one that drew, not one in between
        const bool same = path == st.shown;
        std::printf("inkview: %s %s\n", same ? "reloaded" : "showing", path.c_str());
        std::fflush(stdout);
        st.shown = path;
        // The clip goes on when the same file comes back with it; another model starts its first.
        const ModelInfo info = renderer.info();
        const int clip = st.playback && same && st.playback->clip() < int(info.clips.size()) ? st.playback->clip()
                         : info.clips.empty()                                                  ? -1
                                                                                               : 0;
        st.playback.emplace(info, clip, 0.0, st.options->frames > 0 || st.test_run);
        st.status = same ? "reloaded" : "showing " + std::filesystem::path(path).filename().string();
        st.status_since = Clock::now();
        st.title_stale = true;
    } catch (const Failure& failure) {
        // Keep showing the last good mesh; the file may be half written by a bake, or damaged.
        report(st, failure, "kept the previous mesh");
    } catch (const std::bad_alloc&) {
        report(st, path, "out of memory", "kept the previous mesh");
    }
}

// What a drop (or the test seam's drop:PATH) asked for, once it is known: a mesh to show, or a
// line saying why not (a broken model: the window goes on with what it shows).
void take_drop(Renderer& renderer, WindowState& st, LastGood& good, DropBake& drop, std::optional<FileWatch>& watch) {
    if (!st.dropped.empty()) {
        drop.start(std::exchange(st.dropped, std::string()));
        if (drop.busy()) {
            std::printf("inkview: baking %s\n", drop.source().c_str());
            std::fflush(stdout);
            st.status = "baking " + std::filesystem::path(drop.source()).filename().string() + "...";
            st.status_since = Clock::now();
            st.title_stale = true;
        }
    }
    const DropBake::Result result = drop.poll();
    if (result.kind == DropBake::Result::failed) {
        report(st, result.source, result.message, "kept the mesh shown");
    } else if (result.kind == DropBake::Result::ready) {
        reload(renderer, st, good, result.path);
        // --watch follows the model dropped (its source, not the cached bake, which never changes).
        if (watch && st.shown == result.path && st.watched != result.source) {
            st.watched = result.source;
            watch.emplace(result.source);
        }
        st.needs_redraw = true;
    }
}

}  // namespace

int run_window(const Options& options, Clock::time_point start) {
    // --screenshot follows the rules of every output (never the input, a device or a folder;
    // only .png), checked before there is a window.
    if (!options.screenshot.empty()) check_image_output(options.screenshot, {options.input});
    // Checked before there is a window; the hashes are checked meanwhile, and by the end of the
    // upload (a damaged file then exits 3 before anything is drawn).
    Model model = Model::open(options.input, !options.ignore_hashes);
    TestKeys test_keys;
    const std::string file_name = std::filesystem::path(options.input).filename().string();
    // Without --size the default size shrinks to fit the screen.
    GlfwWindow window(options.render.width, options.render.height, "inkview - " + file_name, options.render.msaa,
                      /*fit_screen=*/!options.size_given);
    require_gl_45();
    require_msaa_supported(options.render.msaa);
    glfwSwapInterval(options.frames > 0 ? 0 : 1);  // --frames runs as fast as it can

    // GL objects live in this scope, inside the window's lifetime.
    Renderer renderer(model);  // unmapped once on the GPU: the file may change while we show it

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
    glfwSetDropCallback(window.get(), on_drop);
    // After the window's callbacks: ImGui's take the events first and pass them on to ours.
    SettingsPanel panel(window.get(), options.panel);
    state.panel = &panel;
    state.shown = options.input;
    state.watched = options.input;
    state.test_run = test_keys.active();
    // An animated file plays its clip (clip 0 unless --clip says); --frames and the test script
    // step it a frame at a time so that their pictures repeat.
    state.playback.emplace(renderer.info(), choose_clip(options, renderer.info(), options.input), options.render.time,
                           options.frames > 0 || state.test_run);
    if (options.frames == 0 && !test_keys.active()) {
        std::printf("%s", kWindowKeysHelp);
    }

    // --watch: looked at between events, and at least every kWatchPollSeconds while idle.
    std::optional<FileWatch> watch;
    if (options.watch) watch.emplace(options.input);

    DropBake drop;  // a dropped model being baked

    LastGood good;
    int frame = 0;
    double smoothed_ms = 0.0;
    auto last_title = Clock::now();
    const bool run_free = options.frames > 0;  // --frames: draw every iteration, then quit
    while (!glfwWindowShouldClose(window.get())) {
        if (run_free || state.needs_redraw) {
            glfwPollEvents();
        } else {
            // Idle: wake for the first thing due, the status going, a running bake, the watched file.
            double wait = -1.0;  // none: until an event
            auto sooner = [&](double seconds) { wait = wait < 0.0 ? seconds : std::min(wait, seconds); };
            if (!state.status.empty())
                sooner(std::max(0.01, std::chrono::duration<double>(kStatusShown - (Clock::now() - state.status_since)).count()));
            if (drop.busy()) sooner(kDropPollSeconds);
            if (watch) sooner(kWatchPollSeconds);
            if (wait < 0.0) glfwWaitEvents();
            else glfwWaitEventsTimeout(wait);
        }
        if (watch && watch->changed()) {
            // The file shown is read again; a dropped model is baked again (into a new cache name).
            if (state.watched == state.shown) state.controls.reload = true;
            else state.dropped = state.watched;
        }
        take_drop(renderer, state, good, drop, watch);
        if (!state.status.empty() && Clock::now() - state.status_since >= kStatusShown) {
            state.status.clear();
            state.title_stale = true;
        }
        ViewControls& controls = state.controls;
        if (controls.screenshot || controls.reload) state.needs_redraw = true;
        if (!run_free && !state.needs_redraw && !state.title_stale) continue;
        if (run_free || state.needs_redraw) {
            state.needs_redraw = false;
            if (controls.reload) {
                controls.reload = false;
                reload(renderer, state, good, state.shown);
            }
            int width = 0, height = 0;
            glfwGetFramebufferSize(window.get(), &width, &height);
            if (width <= 0 || height <= 0) {  // minimized
                glfwWaitEvents();
                continue;
            }
            const auto frame_start = Clock::now();
            ClipPlayback& playback = *state.playback;
            playback.advance(seconds_since(state.started));
            controls.settings.clip = playback.clip();
            controls.settings.time = playback.time();
            controls.settings.clip_text = playback.clip() >= 0 ? playback.clip_name() : std::string();
            // The panel first: what it changes this frame is drawn this frame.
            PanelRequests asked;
            FrameDrawer& drawer = RenderInternals::drawer(renderer);
            drawer.timer().enable(panel.shown());
            PanelInfo info;
            info.file_name = std::filesystem::path(state.shown).filename().string();
            info.model = renderer.info();
            info.frame_ms = smoothed_ms;
            info.pass_times = drawer.timer().last_frame();
            info.stroke_segments = panel.shown() ? drawer.stroke_segment_count() : 0;
            info.status = state.status;
            info.playing = playback.playing();
            panel.layout(controls.settings, info, asked);
            // The panel's clip and time are the playback's from now on (a scrub pauses there).
            if (controls.settings.clip != playback.clip()) playback.set_clip(controls.settings.clip);
            else if (controls.settings.time != playback.time()) playback.set_time(controls.settings.time);
            if (asked.toggle_play) playback.toggle(seconds_since(state.started));
            controls.settings.time = playback.time();
            if (asked.save_png) controls.screenshot = true;
            if (asked.reload) controls.reload = true;
            if (asked.print_settings) print_command(window.get(), state);
            if (asked.reset_view) apply_key(controls, ControlKey::reset_view, options.render);
            if (panel.busy()) state.needs_redraw = true;  // a slider held, a menu open: frames keep coming
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            if (!draw_or_go_back(renderer, state, good, width, height)) continue;  // drawn again next turn
            RenderInternals::drawer(renderer).timer().finish_frame();
            const double ms = std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count();
            smoothed_ms = frame == 0 ? ms : 0.9 * smoothed_ms + 0.1 * ms;
            if (frame == 0 && options.profile)
                std::fprintf(stderr, "profile: first frame drawn at %.2f ms after start\n",
                             std::chrono::duration<double, std::milli>(Clock::now() - start).count());
            ++frame;

            if (controls.screenshot) {
                controls.screenshot = false;
                const std::string name = next_screenshot_name();
                try {
                    save_frame(name, width, height);
                    std::printf("inkview: saved %s\n", name.c_str());
                } catch (const Failure& failure) {
                    report(state, failure, "no screenshot saved");
                }
            }
            // S and the panel's button save the picture; --screenshot the window as shown, panel and all.
            panel.render();
            if (playback.playing()) {  // the next frame is due at once (the swap waits for the display)
                state.needs_redraw = true;
                state.title_stale = true;
            }
            // A bake in progress is waited for: a dropped model is shown before the window ends.
            const bool last_frame = ((options.frames > 0 && frame >= options.frames) || test_keys.finished(state)) &&
                                    !drop.busy() && state.dropped.empty();
            if (last_frame && !options.screenshot.empty()) save_frame(options.screenshot, width, height);
            glfwSwapBuffers(window.get());
            if (last_frame) break;
            test_keys.after_frame(window.get(), state);
        }

        // At most twice a second, and always after a lone redraw or a status change, so the
        // title stays current.
        if (Clock::now() - last_title > std::chrono::milliseconds(500) || !state.needs_redraw || state.title_stale) {
            last_title = Clock::now();
            state.title_stale = false;
            glfwSetWindowTitle(window.get(),
                               window_title(std::filesystem::path(state.shown).filename().string(), smoothed_ms,
                                            controls.settings.fins,
                                            state.playback->status() +
                                                (state.status.empty() || state.playback->status().empty() ? "" : " - ") +
                                                state.status)
                                   .c_str());
        }
    }
    if (options.print_settings) print_command(window.get(), state);
    return kExitOk;
}

}  // namespace inkfin
