// The `hatch` pass: strokes along the baked direction field (FELD) in the shadow and in a gray
// band above it, drawn over the fill with the fill's own triangles (hatch.vert / hatch.frag).
// Needs the fill's depth (or its pre-pass) and draws nothing for a file without FELD.
#pragma once

#include "gl_objects.h"
#include "gpu_mesh.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

// What hatching needs beyond the frame block (the light, the cutoff, the ragged noise, the ink);
// no look of its own: frame_drawer.cpp sets every field from InkSettings and the mesh.
struct HatchSettings {
    float band = 0.0f;             // the gray band above the shadow: 0 <= f < band
    float spacing = 0.0f;          // between stripes, world units
    float depth_offset_px = 0.0f;  // the fill's polygon offset (see FillSettings)
    bool two_sided = false;        // as the fill's
};

class HatchPass {
public:
    HatchPass();
    void attach(const GpuMesh& mesh);  // the vertex format over VERT and FELD; says so once when FELD is missing
    // Reads the frame block (frame_block.glsl) where the frame drawer bound it.
    void draw(const GpuMesh& mesh, const HatchSettings& settings);

private:
    GlProgram program_;  // made when first used
    UniformBuffer<HatchBlock> uniforms_;
    GlVertexArray vertex_array_;
    bool told_no_field_ = false;
};

}  // namespace inkfin
