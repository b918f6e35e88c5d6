// A single-sample copy of the frame's depth so far, for passes that must read it (the chained
// strokes decide visibility on their centre line, against what the fill drew). The target may
// be inkview's own framebuffer, a window's or an embedding program's, multisampled or not: the
// copy takes the bound draw framebuffer's depth format, as a blit requires.
#pragma once

#include <epoxy/gl.h>

#include "gl_objects.h"

namespace inkfin {

class DepthCopy {
public:
    // Copies the viewport's depth from the bound draw framebuffer; returns the texture (depth in
    // .r, texel (0, 0) the viewport's corner), or 0 when that framebuffer has no depth to copy.
    GLuint copy(int x, int y, int width, int height);

private:
    GlTexture texture_;
    GlFramebuffer framebuffer_;
    int width_ = 0, height_ = 0;
    GLenum format_ = 0;
};

}  // namespace inkfin
