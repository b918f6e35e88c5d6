#include "framebuffer.h"

#include <cstring>
#include <string>

#include "inkfin/failure.h"
#include "gl_check.h"

namespace inkfin {

namespace {

GlFramebuffer framebuffer_with(GLuint color, GLuint depth) {
    GLuint name = 0;
    glCreateFramebuffers(1, &name);
    GlFramebuffer framebuffer(name);
    glNamedFramebufferRenderbuffer(name, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    if (depth) glNamedFramebufferRenderbuffer(name, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    GLenum status = glCheckNamedFramebufferStatus(name, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw InternalError("the offscreen framebuffer is incomplete (status " + std::to_string(status) + ")");
    return framebuffer;
}

}  // namespace

OffscreenFramebuffer::OffscreenFramebuffer(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples > 1 ? samples : 0) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width > max_size || height > max_size)
        throw InternalError("the image size " + std::to_string(width) + "x" + std::to_string(height) +
                            " is above this GL's largest framebuffer side, " + std::to_string(max_size));
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (samples_ > max_samples)
        throw InternalError("--msaa " + std::to_string(samples_) + " is above this GL's " +
                            std::to_string(max_samples) + " samples");
    GLuint names[3];
    glCreateRenderbuffers(3, names);
    color_ = GlRenderbuffer(names[0]);
    depth_ = GlRenderbuffer(names[1]);
    resolved_color_ = GlRenderbuffer(names[2]);
    glNamedRenderbufferStorageMultisample(color_.get(), samples_, GL_RGBA8, width, height);
    glNamedRenderbufferStorageMultisample(depth_.get(), samples_, GL_DEPTH_COMPONENT24, width, height);
    framebuffer_ = framebuffer_with(color_.get(), depth_.get());
    if (samples_ > 1) {
        glNamedRenderbufferStorage(resolved_color_.get(), GL_RGBA8, width, height);
        resolved_ = framebuffer_with(resolved_color_.get(), 0);
    }
    check_gl("creating the offscreen framebuffer");
}

void OffscreenFramebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    glViewport(0, 0, width_, height_);
}

void OffscreenFramebuffer::resolve() const {
    if (samples_ > 1) {
        glBlitNamedFramebuffer(framebuffer_.get(), resolved_.get(), 0, 0, width_, height_, 0, 0, width_, height_,
                               GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_.get());
    } else {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.get());
    }
}

Image read_pixels(int width, int height) {
    Image image;
    image.width = width;
    image.height = height;
    const size_t row = size_t(width) * 4;
    std::vector<uint8_t> bottom_up(row * size_t(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    check_gl("reading the frame back");
    image.rgba.resize(bottom_up.size());
    for (int y = 0; y < height; ++y)
        std::memcpy(&image.rgba[size_t(y) * row], &bottom_up[size_t(height - 1 - y) * row], row);
    return image;
}

}  // namespace inkfin
