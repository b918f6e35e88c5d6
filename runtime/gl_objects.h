// Owning handles for GL object names, so a throw anywhere releases what was made.
// They must be destroyed while the context is current (the apps keep the context outliving them).
#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace inkfin {

template <void (*Delete)(GLuint)>
class GlHandle {
public:
    GlHandle() = default;
    explicit GlHandle(GLuint name) : name_(name) {}
    ~GlHandle() { reset(); }
    GlHandle(GlHandle&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
    GlHandle& operator=(GlHandle&& other) noexcept {
        if (this != &other) {
            reset();
            name_ = std::exchange(other.name_, 0);
        }
        return *this;
    }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;

    GLuint get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    void reset() {
        if (name_) Delete(name_);
        name_ = 0;
    }

private:
    GLuint name_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint name) { glDeleteBuffers(1, &name); }
inline void vertex_array(GLuint name) { glDeleteVertexArrays(1, &name); }
inline void texture(GLuint name) { glDeleteTextures(1, &name); }
inline void framebuffer(GLuint name) { glDeleteFramebuffers(1, &name); }
inline void renderbuffer(GLuint name) { glDeleteRenderbuffers(1, &name); }
inline void program(GLuint name) { glDeleteProgram(name); }
inline void shader(GLuint name) { glDeleteShader(name); }
inline void query(GLuint name) { glDeleteQueries(1, &name); }
}  // namespace gl_delete

using GlBuffer = GlHandle<gl_delete::buffer>;
using GlVertexArray = GlHandle<gl_delete::vertex_array>;
using GlTexture = GlHandle<gl_delete::texture>;
using GlFramebuffer = GlHandle<gl_delete::framebuffer>;
using GlRenderbuffer = GlHandle<gl_delete::renderbuffer>;
using GlProgram = GlHandle<gl_delete::program>;
using GlShader = GlHandle<gl_delete::shader>;
using GlQuery = GlHandle<gl_delete::query>;

inline GlBuffer create_buffer() {
    GLuint name = 0;
    glCreateBuffers(1, &name);
    return GlBuffer(name);
}
inline GlVertexArray create_vertex_array() {
    GLuint name = 0;
    glCreateVertexArrays(1, &name);
    return GlVertexArray(name);
}

}  // namespace inkfin
