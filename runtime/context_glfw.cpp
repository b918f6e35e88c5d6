#include "context_glfw.h"

#include <algorithm>

#include "inkfin/failure.h"

namespace inkfin {

namespace {

std::string last_glfw_error() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "no reason given";
}

}  // namespace

namespace {

// Scales width x height down, keeping its shape, to 90% of the primary monitor's work area (the
// screen less its panels) when it is larger; unchanged where GLFW knows no monitor.
void fit_to_screen(int& width, int& height) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    if (!monitor) return;
    int x = 0, y = 0, area_width = 0, area_height = 0;
    glfwGetMonitorWorkarea(monitor, &x, &y, &area_width, &area_height);
    if (area_width <= 0 || area_height <= 0) return;
    const double scale = std::min({1.0, 0.9 * area_width / width, 0.9 * area_height / height});
    width = std::max(1, int(width * scale));
    height = std::max(1, int(height * scale));
}

}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title, int samples, bool fit_screen) {
    if (!glfwInit())
        throw InternalError("cannot open a window (" + last_glfw_error() +
                            "); without a display use --headless -o OUT.png");
    if (fit_screen) fit_to_screen(width, height);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RED_BITS, 8);
    glfwWindowHint(GLFW_GREEN_BITS, 8);
    glfwWindowHint(GLFW_BLUE_BITS, 8);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_SAMPLES, samples > 1 ? samples : 0);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        std::string reason = last_glfw_error();
        glfwTerminate();
        throw InternalError("cannot create an OpenGL 4.5 core window: " + reason);
    }
    glfwMakeContextCurrent(window_);
}

GlfwWindow::~GlfwWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

}  // namespace inkfin
