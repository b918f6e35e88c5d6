// A headless OpenGL 4.5 core context: EGL on Mesa's surfaceless platform, no config, no
// surface (EGL_KHR_no_config_context, EGL_KHR_surfaceless_context). Draw into a Framebuffer.
#pragma once

#include <epoxy/egl.h>

namespace inkfin {

class EglContext {
public:
    // Creates the context and makes it current; throws InternalError naming what is missing.
    EglContext();
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace inkfin
