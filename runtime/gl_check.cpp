#include "gl_check.h"

#include <algorithm>

#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "inkfin/failure.h"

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

void buffer_storage_checked(unsigned buffer, size_t bytes, const void* data, unsigned flags, const char* what) {
    // GL takes 64-bit sizes, but drivers address a buffer's contents with 32-bit signed offsets
    // in places (llvmpipe's shaders crashed on a 2.7 GB buffer that it had allocated fine).
    constexpr size_t kMaxBufferBytes = (size_t(1) << 31) - 1;
    if (bytes > kMaxBufferBytes)
        throw InternalError(std::string("too_large: ") + what + " needs " + std::to_string(bytes) +
                            " bytes in one buffer, above the 2 GiB a GL buffer is given here");
    // Test seam: INKFIN_TEST_BUFFER_LIMIT=BYTES lowers that cap, so the window tests can make a
    // small mesh's paper fins fail as a huge mesh's do.
    if (const char* forced = std::getenv("INKFIN_TEST_BUFFER_LIMIT"); forced && *forced) {
        const unsigned long long limit = std::strtoull(forced, nullptr, 10);
        if (bytes > limit)
            throw InternalError(std::string("too_large: ") + what + " needs " + std::to_string(bytes) +
                                " bytes in one buffer, above the test limit of " + std::to_string(limit));
    }
    check_gl("before allocating a buffer");  // an earlier error must not be blamed on this one
    glNamedBufferStorage(buffer, GLsizeiptr(bytes), data, flags);
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) return;
    while (glGetError() != GL_NO_ERROR) {
    }
    throw InternalError(std::string(error == GL_OUT_OF_MEMORY ? "out of GPU memory" : "cannot allocate a buffer") +
                        ": " + what + " needs " + std::to_string(bytes) + " bytes");
}

const char* gl_renderer_name() {
    const GLubyte* name = glGetString(GL_RENDERER);
    return name ? reinterpret_cast<const char*>(name) : "unknown renderer";
}

const char* gl_version_name() {
    const GLubyte* name = glGetString(GL_VERSION);
    return name ? reinterpret_cast<const char*>(name) : "unknown version";
}

unsigned compute_groups(size_t count, unsigned group_size, unsigned max_groups) {
    return unsigned(std::min((count + group_size - 1) / group_size, size_t(max_groups)));
}

}  // namespace inkfin
