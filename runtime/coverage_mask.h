// Where the model covers the picture, as a one-channel texture of half the viewport's size: what
// the outline's simplification rule (fin_rule.glsl, silhouette_dropped) reads to tell the
// model's outer outline (paper on one side) from a silhouette inside its picture (model on both
// sides), which normals alone cannot tell apart near the rim of a bumpy scan.
#pragma once

#include "gl_objects.h"
#include "gpu_mesh.h"

namespace inkfin {

class CoverageMask {
public:
    void attach(const GpuMesh& mesh);  // forgets the previous mesh's buffers
    // Draws the attached mesh's triangles into the mask for a width x height viewport (the mask is
    // half that on each side, rounded up: the rule asks about points a few pixels from a line, and
    // a quarter of the pixels is a quarter of the cost on a software rasterizer) and restores the
    // framebuffer binding and viewport it found. Compiles its program the first time. The camera
    // is the frame block's (frame_block.glsl), where the frame drawer bound it.
    void draw(const GpuMesh& mesh, int width, int height);
    GLuint texture() const { return texture_.get(); }

private:
    void resize(int width, int height);

    GlProgram program_;
    GlVertexArray vertex_array_;
    GlTexture texture_;
    GlFramebuffer framebuffer_;
    int width_ = 0, height_ = 0;
};

}  // namespace inkfin
