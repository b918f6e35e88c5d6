// The `outline` pass: the paper's fins from the EVO section, in one of three modes that draw
// the same image (see fin_common.glsl):
//   paper    every EVO four times with a corner index (McGuire & Hughes' layout), expanded on the
//            GPU from the EVO section the first time the mode is used; 304 + 24 bytes per edge
//   pulled   the EVO section itself as a storage buffer, edge and corner from gl_VertexID, drawn
//            in batches over one shared 192 KiB index pattern (so each corner is shaded once)
//   geometry the EVO section as vertex attributes, one point per edge, a geometry shader emits
//            the quad; no extra memory
// Which edges are drawn is fin_rule.h's (shared with the outline's segments). Lines are
// depth-tested (not written) against what the fill or its depth pre-pass left.
#pragma once

#include <cstddef>
#include <optional>

#include "fin_rule.h"
#include "gl_objects.h"
#include "gpu_mesh.h"
#include "inkfin/render.h"
#include "stroke_texture.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

class OutlinePass {
public:
    OutlinePass();
    void attach(const GpuMesh& mesh);  // forgets the previous mesh's buffers
    // Compiles the mode's program and, for paper, builds its layout: what the first draw would
    // otherwise do on the way. Throws InternalError when the mesh is beyond this GL's limits.
    void prepare(const GpuMesh& mesh, FinMode mode);
    // Throws InternalError when the mesh is beyond this GL's limits for the mode. The shaders read
    // `frame` where the frame drawer bound it (frame_block.glsl); here only its soft_edges.
    void draw(const GpuMesh& mesh, const FrameBlock& frame, const OutlineSettings& settings);
    // Whether the outline's simplification rule runs for `mesh` at `simplify` (SNRM, S > 0, and
    // the edges' smoothed normals within this GL's storage block size): the coverage mask is
    // drawn only then.
    bool simplification_applies(const GpuMesh& mesh, float simplify) const;
    // A posed mesh drawn in `mode` reads its fins through EDGE from the posed vertices, so its
    // EVOs need not be written again for the frame (false for paper fins, or beyond the GL's
    // storage block size: then the pose stage's EVOs are read).
    bool reads_posed_edges(const GpuMesh& mesh, FinMode mode) const;
    // GPU memory the mode needs beyond the mesh's own buffers (its EVO section included there).
    static size_t extra_bytes(FinMode mode, uint32_t edge_count);

private:
    const GlProgram& program_for(FinMode mode);
    void build_paper_layout(const GpuMesh& mesh);
    void expand_paper_layout(const GpuMesh& mesh);  // the corners from the mesh's EVOs as they are now
    void check_storage_limit(size_t bytes, const char* what) const;

    StrokeTexture stroke_;
    GlProgram paper_program_, pulled_program_, geometry_program_, expand_program_;  // made when first used
    UniformBuffer<FinBlock> uniforms_;
    UniformBuffer<PaperExpandBlock> expand_uniforms_;
    GlVertexArray empty_vertex_array_;     // pulled: no attributes, only the index pattern
    GlVertexArray evo_vertex_array_;       // geometry: the EVO section as attributes
    GlVertexArray paper_vertex_array_;     // paper: the expanded corners and their indices
    GlBuffer paper_corners_, paper_indices_;
    uint64_t paper_evos_serial_ = 0;  // the mesh's evos_serial the corners were expanded from
    GlBuffer pulled_pattern_;  // pulled: the two triangles of kPulledBatchEdges fins, shared by all batches
    GLint max_storage_block_bytes_ = 0;
};

}  // namespace inkfin
