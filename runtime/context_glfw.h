// A window with an OpenGL 4.5 core context (GLFW). Its default framebuffer has the offscreen
// one's formats (RGBA8, 24-bit depth, one sample), so both draw the same pixels.
#pragma once

#define GLFW_INCLUDE_NONE
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <string>

namespace inkfin {

class GlfwWindow {
public:
    // Throws InternalError when there is no display or no 4.5 context. With `fit_screen` a window
    // larger than 90% of the primary monitor's work area is scaled down to fit it, keeping its
    // shape (inkview's default 1024x1024 on a 1024x768 display).
    GlfwWindow(int width, int height, const std::string& title, int samples = 0, bool fit_screen = false);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;
    GLFWwindow* get() const { return window_; }

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace inkfin
