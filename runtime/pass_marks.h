// The `marks` pass: small ink marks (strokes, ticks, arcs) at the seeds the bake placed on the
// surface (SEED), oriented by its direction field (FELD) projected to the screen. One quad per
// seed, pulled from the seed buffer by marks.vert, which also decides which marks the style
// keeps (lit band by the terminator, curved regions) and thins them to a fixed density on screen.
// Depth-tested against the fill (or its depth pre-pass), never written.
#pragma once

#include "gl_objects.h"
#include "gpu_mesh.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

// What the marks need beyond the frame block (camera, light, cutoff, ink, viewport);
// no look of its own: frame_drawer.cpp sets every field from InkSettings.
struct MarkSettings {
    float band = 0.0f;       // kept where 0 < n.l - alpha < band ...
    float curvature = 0.0f;  // ... or where |k1| * radius > curvature
    float size_px = 0.0f;
};

class MarksPass {
public:
    MarksPass();
    // Compiles the program when the mesh has marks; says once on stderr when it has none.
    void prepare(const GpuMesh& mesh);
    // Reads the frame block (frame_block.glsl) where the frame drawer bound it.
    void draw(const GpuMesh& mesh, const MarkSettings& settings);

private:
    GlProgram program_;  // made when first used
    UniformBuffer<MarksBlock> uniforms_;
    GlVertexArray empty_vertex_array_;
    bool told_no_marks_ = false;
};

}  // namespace inkfin
