#include "context_egl.h"

#include <cstdio>
#include <string>

#include "inkfin/failure.h"

namespace inkfin {

namespace {

std::string egl_error_text() {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "EGL error 0x%04x", unsigned(eglGetError()));
    return buffer;
}

}  // namespace

EglContext::EglContext() {
    // Client extensions are queried without a display.
    if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless") ||
        !epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base"))
        throw InternalError("EGL has no surfaceless platform (EGL_MESA_platform_surfaceless); "
                            "headless rendering needs Mesa's EGL");
    display_ = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) throw InternalError("no surfaceless EGL display: " + egl_error_text());
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor))
        throw InternalError("eglInitialize failed: " + egl_error_text());
    for (const char* extension : {"EGL_KHR_no_config_context", "EGL_KHR_surfaceless_context",
                                  "EGL_KHR_create_context"}) {
        if (!epoxy_has_egl_extension(display_, extension))
            throw InternalError(std::string("EGL display lacks ") + extension);
    }
    if (!eglBindAPI(EGL_OPENGL_API)) throw InternalError("eglBindAPI(OpenGL) failed: " + egl_error_text());

    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION, 4,
        EGL_CONTEXT_MINOR_VERSION, 5,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_NONE,
    };
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT)
        throw InternalError("cannot create an OpenGL 4.5 core context: " + egl_error_text());
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
        throw InternalError("eglMakeCurrent failed: " + egl_error_text());
}

EglContext::~EglContext() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

}  // namespace inkfin
