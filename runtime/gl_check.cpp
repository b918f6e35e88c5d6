#include "gl_check.h"

#include <epoxy/gl.h>

#include <cstdio>
#include <string>

#include "errors.h"

namespace inkfin {

void require_gl_45() {
    int version = epoxy_gl_version();  // 45 for 4.5
    if (version < 45)
        throw InternalError("OpenGL 4.5 is needed, the context has " + std::to_string(version / 10) +
                            "." + std::to_string(version % 10) + " (" + gl_renderer_name() + ")");
}

void check_gl(const char* what) {
    GLenum first = glGetError();
    if (first == GL_NO_ERROR) return;
    while (glGetError() != GL_NO_ERROR) {
    }
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(first));
    throw InternalError(std::string("GL error ") + code + " in " + what);
}

const char* gl_renderer_name() {
    const GLubyte* name = glGetString(GL_RENDERER);
    return name ? reinterpret_cast<const char*>(name) : "unknown renderer";
}

const char* gl_version_name() {
    const GLubyte* name = glGetString(GL_VERSION);
    return name ? reinterpret_cast<const char*>(name) : "unknown version";
}

}  // namespace inkfin
