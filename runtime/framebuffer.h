// Where frames are drawn: an offscreen framebuffer (headless) or the window's default one,
// and reading either back into an Image.
#pragma once

#include "gl_objects.h"
#include "image.h"

namespace inkfin {

// RGBA8 color and 24-bit depth, the same formats as the window asks for, so headless and
// window frames are the same pixels. With samples > 1 it draws multisampled and resolve()
// averages into a single-sampled copy for reading.
class OffscreenFramebuffer {
public:
    // Throws InternalError when the size or samples pass GL's limits or it is incomplete.
    OffscreenFramebuffer(int width, int height, int samples = 0);
    void bind() const;
    // Makes the picture readable by read_pixels (binds it as the read framebuffer).
    void resolve() const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_, samples_;
    GlRenderbuffer color_, depth_, resolved_color_;
    GlFramebuffer framebuffer_, resolved_;
};

// Reads the bound read framebuffer's color (GL_BACK for the window before the swap).
Image read_pixels(int width, int height);

}  // namespace inkfin
