// The `shadow` and `smooth-silhouette` passes: lines that follow the surface, not its edges.
// Every frame two compute shaders (contour_vertex_values.comp, contour_extract.comp) find, per triangle, the segment where a
// per-vertex function crosses zero (n.l - alpha + ragged noise, or n.v) and appends it to a
// storage buffer with the count of an indirect draw; the segments are then drawn as pixel-wide
// stroke quads (contour_stroke.vert/.frag) without the CPU seeing them. A moving light or camera
// costs the CPU one 16-byte reset, one uniform block upload and a few GL calls.
#pragma once

#include <cstdint>
#include <vector>

#include "gl_objects.h"
#include "glsl_types.h"
#include "gpu_mesh.h"
#include "stroke_chains.h"
#include "stroke_texture.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

enum class ContourKind { shadow, silhouette };

// What the surface strokes need beyond the frame block (camera, light, cutoff, ragged noise, ink,
// viewport, soft edges). No look of its own: frame_drawer.cpp sets every field from InkSettings.
struct ContourSettings {
    float line_width_px = 0.0f;
    float taper = 0.0f;  // 0..1: how much the width varies along a stroke
    // Chained strokes (stroke_chains.h) or, off, each segment on its own (the paper's look).
    bool chained = true;
    ChainLook chain;   // the chained strokes' look (its stroke period is set by the pass)
    GLuint depth = 0;  // chained: the frame's depth so far (a single-sample copy), 0: none
    int viewport_x = 0, viewport_y = 0;
};

// One extracted segment, declared once for the shaders and for C++ (shaders/contour_segment.glsl),
// read with GLSL's vector types spelled as plain C++ structs.
namespace glsl {
#include "contour_segment.glsl"
}  // namespace glsl
using ContourSegment = glsl::Segment;
static_assert(sizeof(ContourSegment) == 64, "std430 lays the shader's Segment out in 64 bytes");

class ContourPass {
public:
    explicit ContourPass(ContourKind kind);
    void attach(const GpuMesh& mesh);  // sizes the segment buffer for the mesh (see pieces_per_triangle)
    // Makes the buffers and compiles the programs (once); throws InternalError when the mesh is
    // beyond this GL's limits.
    void prepare(const GpuMesh& mesh);
    // Extracts this frame's segments and draws them, depth-tested against what is in the depth
    // buffer. The shaders read `frame` where the frame drawer bound it (frame_block.glsl); the
    // stroke parameter's plane and scale are computed here from the same numbers.
    void draw(const GpuMesh& mesh, const FrameBlock& frame, const ContourSettings& settings);
    // The segments of the last draw, read back (for tests: --dump-segments).
    std::vector<ContourSegment> read_segments() const;
    // How many segments the last draw of this pass drew.
    uint32_t segment_count() const;
    // The last chained draw's strokes (--dump-strokes); empty after an unchained one.
    std::vector<DrawnStroke> read_strokes() const;
    // The next chained draw starts afresh (the brush is not carried from the last frame).
    void forget_strokes() { chains_.forget(); }
    // The chain stage's GL calls in the last chained draw.
    int chain_gl_calls() const { return chains_.gl_calls(); }
    ContourKind kind() const { return kind_; }

private:
    void create_buffers(const GpuMesh& mesh);  // the segment, value and draw-command buffers
    uint32_t pieces_per_triangle() const;  // segments one triangle can give
    void extract(const GpuMesh& mesh);
    void link(const GpuMesh& mesh);  // contour_link.comp: the links the chains follow

    ContourKind kind_;
    StrokeTexture stroke_;
    GlProgram values_program_, extract_program_, stroke_program_, link_program_;  // made when first used
    UniformBuffer<ContourBlock> uniforms_;  // one block for the three programs
    GlVertexArray empty_vertex_array_;
    GlBuffer vertex_values_, segments_, draw_command_;
    GlBuffer triangle_segments_, links_;  // per triangle its first slot; per segment its links
    StrokeChains chains_;
    bool drew_chained_ = false;
    bool chains_attached_ = false;
    uint32_t capacity_ = 0;
    GLint max_storage_block_bytes_ = 0;
};

}  // namespace inkfin
