// The outline's edges as linked segments on the GPU, every frame: what the stroke chaining of
// the outline starts from. Two compute programs, a fixed handful of GL calls whatever the mesh:
//   outline_extract.comp  per edge, the fins' own rule (fin_rule.glsl, set up by fin_rule.h
//                         exactly as the fins set it up): each drawn edge becomes a segment;
//   outline_link.comp     two dispatches sized on the GPU by the segments found: the ends that
//                         meet at a welded vertex are linked (two ends: always; a junction: by
//                         screen direction, straightest first, under a turn of 120 degrees).
// Nothing is drawn here, and the CPU touches no segment (read_back() is for tests).
//
// The buffers, as the chain stage reads them:
//   segments()      ContourSegment (shaders/contour_segment.glsl, 64 bytes) per segment: a.xyz,
//                   b.xyz the edge's ends in world space (EDGE's v0, then v1; .w 0); edges =
//                   (v0, 0xfffffffe, v1, 0xfffffffe), the welded vertices as the ends' keys;
//                   info.x bit 0 / bit 1: end a / b has no continuation by the rule (a line's
//                   end, an arm left at a junction, or an end past the 8 a vertex's table holds);
//                   info.yzw 0.
//   links()         a uvec2 per segment (a's, b's): other_segment * 2 + other_end (0 its a, 1 its
//                   b), or kNoLink. Symmetric, and a function of the segments alone (not of the
//                   order the GPU's atomics gave out their slots).
//   draw_command()  glDrawArraysIndirect's {6 x segments found, 1, 0, 0} (found may pass
//                   capacity(): those are counted, not stored), then at byte 16 the link
//                   dispatch's group counts (glDispatchComputeIndirect's x, y, z).
#pragma once

#include <cstdint>
#include <vector>

#include "fin_rule.h"
#include "gl_objects.h"
#include "gpu_mesh.h"
#include "pass_contour.h"  // ContourSegment: the surface strokes' segment layout, shared
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

class OutlineSegments {
public:
    static constexpr uint32_t kNoLink = 0xffffffffu;
    struct Links {
        uint32_t a = kNoLink, b = kNoLink;
    };
    struct ReadBack {
        std::vector<ContourSegment> segments;  // the stored ones, in slot order
        std::vector<Links> links;              // one per stored segment
        uint32_t found = 0;                    // segments the frame found, stored or not
    };

    // `max_capacity` caps the segment buffer below what the mesh and the GL allow (tests: what a
    // frame that finds more than fits does). Needs a current context.
    explicit OutlineSegments(uint32_t max_capacity = UINT32_MAX);
    void attach(const GpuMesh& mesh);  // forgets the previous mesh's buffers
    // Makes the buffers (room for a segment per edge, capped at the GL's storage block size with
    // a note) and compiles the programs, once. Throws InternalError when what the shaders read
    // whole is beyond this GL's limits.
    void prepare(const GpuMesh& mesh);
    // This frame's segments and links. The shaders read the frame block where the caller bound
    // it (frame_block.glsl: the frame drawer does, before the passes), `frame` being what it
    // holds; the rule's settings are the fins' (OutlineSettings::coverage this frame's mask when
    // simplification applies, else 0). A posed mesh is read through EDGE from its posed vertices.
    void extract(const GpuMesh& mesh, const FrameBlock& frame, const OutlineSettings& settings);

    GLuint segments() const { return segments_.get(); }
    GLuint links() const { return links_.get(); }
    GLuint draw_command() const { return commands_.get(); }
    uint32_t capacity() const { return capacity_; }
    ReadBack read_back() const;  // the last extract()'s, for tests (empty before any)

private:
    uint32_t max_capacity_;
    GlProgram extract_program_, link_program_;
    UniformBuffer<FinBlock> rule_uniforms_;
    UniformBuffer<OutlineSegmentsBlock> uniforms_;
    GlTexture evo_texels_;  // the mesh's EVOs as a texture buffer (RGB32F)
    GlBuffer segments_, links_, commands_, end_counts_, end_slots_;
    uint32_t capacity_ = 0;
    GLint max_storage_block_bytes_ = 0;
    GLint max_texture_buffer_texels_ = 0;
};

}  // namespace inkfin
