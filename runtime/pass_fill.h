// The `fill` pass: the mesh's triangles with Brown's thresholded shading. Also draws the same
// triangles into depth alone, for line passes drawn without the fill.
#pragma once

#include "gl_objects.h"
#include "gpu_mesh.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

// What the fill needs beyond the frame block (the light, the cutoff, the ragged noise, soft
// edges). No look of its own: frame_drawer.cpp sets every field from InkSettings and the mesh.
struct FillSettings {
    // Pushes the surface back by this many pixels' worth of its own depth slope, so lines lying
    // on it (a fin reaches half a line width inside the silhouette) pass the depth test.
    float depth_offset_px = 0.0f;
    bool two_sided = false;  // back faces lit as their other side (open meshes; see fill.frag)
};

class FillPass {
public:
    FillPass();
    void attach(const GpuMesh& mesh);  // builds the vertex format over the mesh's buffers
    // Reads the frame block (frame_block.glsl) where the frame drawer bound it.
    void draw(const GpuMesh& mesh, const FillSettings& settings, bool depth_only);

private:
    GlProgram program_;
    UniformBuffer<FillBlock> uniforms_;
    GlVertexArray vertex_array_;
};

}  // namespace inkfin
