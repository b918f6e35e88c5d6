// inkfin_embed: a window of your own, drawing a baked model with the inkfin renderer
// (inkfin/render.h). The camera turns about the model; Esc closes the window.
//   inkfin_embed MODEL.emesh [--frames N]     N: quit after N frames (0: run until closed)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#define GLFW_INCLUDE_NONE  // the renderer loads GL itself; this program makes no GL call
#include <GLFW/glfw3.h>

#include <inkfin/render.h>

namespace {

void on_key(GLFWwindow* window, int key, int, int action, int) {
    if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

int run(const char* path, long frames) {
    // The file is mapped and checked before there is a window: a bad file is one clear line.
    inkfin::Model model = inkfin::Model::open(path);

    if (!glfwInit()) throw std::runtime_error("GLFW cannot start (no display?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    GLFWwindow* window = glfwCreateWindow(800, 600, "inkfin embed", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        throw std::runtime_error("no OpenGL 4.5 core window");
    }
    glfwMakeContextCurrent(window);
    glfwSetKeyCallback(window, on_key);
    glfwSwapInterval(frames > 0 ? 0 : 1);
    {
        inkfin::Renderer renderer(model);  // on this window's context; the file is unmapped now
        inkfin::InkSettings look;          // inkview's defaults: fill and outline
        look.passes.shadow = true;         // and the stroke along the shadow's edge
        look.passes.marks = renderer.info().has_marks;
        look.ragged_amount = 0.3f;
        for (long frame = 0; !glfwWindowShouldClose(window) && (frames == 0 || frame < frames); ++frame) {
            int width = 0, height = 0;
            glfwGetFramebufferSize(window, &width, &height);
            if (width > 0 && height > 0) {
                renderer.resize(width, height);
                const float azimuth = float(glfwGetTime()) * 20.0f;  // degrees a second
                renderer.draw(look, inkfin::orbit_camera(renderer.info(), azimuth, 15.0f, width, height));
            }
            glfwSwapBuffers(window);
            glfwPollEvents();
        }
        std::printf("inkfin_embed: drew %s (%u triangles)\n", path, renderer.info().triangles);
    }  // the renderer's GL objects go while the context is still current
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    long frames = 0;
    if (argc == 4 && std::strcmp(argv[2], "--frames") == 0) frames = std::strtol(argv[3], nullptr, 10);
    if ((argc != 2 && argc != 4) || frames < 0) {
        std::fprintf(stderr, "usage: inkfin_embed MODEL.emesh [--frames N]\n");
        return 1;
    }
    try {
        return run(argv[1], frames);
    } catch (const inkfin::Failure& failure) {
        std::fprintf(stderr, "inkfin_embed: error: %s: %s\n", failure.subject().empty() ? argv[1] : failure.subject().c_str(),
                     failure.what());
        return failure.code();
    } catch (const std::exception& error) {
        std::fprintf(stderr, "inkfin_embed: error: %s\n", error.what());
        return 1;
    }
}
