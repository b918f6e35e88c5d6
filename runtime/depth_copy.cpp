#include "depth_copy.h"

namespace inkfin {

namespace {

// The internal format a blit needs to copy `framebuffer`'s depth: the same as its own; 0 when it
// has none.
GLenum depth_format_of(GLuint framebuffer) {
    const GLenum depth = framebuffer ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
    const GLenum stencil = framebuffer ? GL_STENCIL_ATTACHMENT : GL_STENCIL;
    GLint type = GL_NONE;
    glGetNamedFramebufferAttachmentParameteriv(framebuffer, depth, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (framebuffer && type == GL_NONE) return 0;
    GLint depth_bits = 0, stencil_bits = 0, component = GL_NONE;
    glGetNamedFramebufferAttachmentParameteriv(framebuffer, depth, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth_bits);
    glGetNamedFramebufferAttachmentParameteriv(framebuffer, depth, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE,
                                               &component);
    GLint stencil_type = GL_NONE;
    glGetNamedFramebufferAttachmentParameteriv(framebuffer, stencil, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
                                               &stencil_type);
    if (!framebuffer || stencil_type != GL_NONE)
        glGetNamedFramebufferAttachmentParameteriv(framebuffer, stencil, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
                                                   &stencil_bits);
    while (glGetError() != GL_NO_ERROR) {
    }
    if (depth_bits == 0) return 0;
    const bool floating = component == GL_FLOAT;
    if (stencil_bits > 0) return floating ? GL_DEPTH32F_STENCIL8 : GL_DEPTH24_STENCIL8;
    if (floating) return GL_DEPTH_COMPONENT32F;
    if (depth_bits == 16) return GL_DEPTH_COMPONENT16;
    if (depth_bits == 32) return GL_DEPTH_COMPONENT32;
    return GL_DEPTH_COMPONENT24;
}

}  // namespace

GLuint DepthCopy::copy(int x, int y, int width, int height) {
    GLint bound = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    const GLenum format = depth_format_of(GLuint(bound));
    if (format == 0 || width <= 0 || height <= 0) return 0;
    if (!texture_ || format != format_ || width != width_ || height != height_) {
        GLuint name = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &name);
        texture_ = GlTexture(name);
        glTextureStorage2D(name, 1, format, width, height);
        // One level: without these filters the texture is incomplete and reads as 0.
        glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glCreateFramebuffers(1, &name);
        framebuffer_ = GlFramebuffer(name);
        const bool with_stencil = format == GL_DEPTH24_STENCIL8 || format == GL_DEPTH32F_STENCIL8;
        glNamedFramebufferTexture(name, with_stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                  texture_.get(), 0);
        format_ = format;
        width_ = width;
        height_ = height;
    }
    glBlitNamedFramebuffer(GLuint(bound), framebuffer_.get(), x, y, x + width, y + height, 0, 0, width, height,
                           GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    if (glGetError() != GL_NO_ERROR) {
        while (glGetError() != GL_NO_ERROR) {
        }
        return 0;  // a target the blit cannot read: every stroke point counts as seen
    }
    return texture_.get();
}

}  // namespace inkfin
