#include "outline_segments.h"

#include <algorithm>
#include <cstddef>
#include <string>

#include "inkfin/failure.h"
#include "gl_check.h"
#include "notes.h"
#include "pose_stage.h"
#include "shader_program.h"

namespace inkfin {

namespace {

constexpr GLuint kGroupSize = 64;  // local_size_x of both programs
// outline_extract.comp strides over the edges, so this many groups cover any mesh.
constexpr GLuint kMaxExtractGroups = 4096;
constexpr uint32_t kTableSize = 8;  // outline_link.comp's slots per vertex
constexpr size_t kLinksBytes = 2 * sizeof(uint32_t);
// The shaders' bindings. Storage: 0 links, 1 end counts, 2 segments, 3 commands, 4 end slots,
// kEvoEdgesBinding the edge keys (fin_rule.cpp binds 5, 6 and, posed, 7 and 8); texture unit 4
// the EVOs (0 is the strokes' brush, 3 the coverage mask).
constexpr GLuint kLinksBinding = 0, kEndCountsBinding = 1, kSegmentsBinding = 2, kCommandsBinding = 3,
                 kEndSlotsBinding = 4;
constexpr GLuint kEvoUnit = 4;
// Reset before each extraction: the draw command {no segments, one instance}, then the link
// dispatch's groups {none yet, 1, 1} (outline_extract.comp raises x as it stores segments).
constexpr GLuint kEmptyCommands[8] = {0, 1, 0, 0, 0, 1, 1, 0};
constexpr GLintptr kLinkDispatchOffset = 4 * sizeof(GLuint);

}  // namespace

OutlineSegments::OutlineSegments(uint32_t max_capacity) : max_capacity_(max_capacity) {
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_storage_block_bytes_);
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texture_buffer_texels_);
}

void OutlineSegments::attach(const GpuMesh&) {
    // Made by prepare(), when the segments are first asked for: a frame that never asks should
    // not allocate (and the driver zero) 72 bytes an edge and 36 a vertex at every load.
    segments_ = {};
    links_ = {};
    commands_ = {};
    end_counts_ = {};
    end_slots_ = {};
    evo_texels_ = {};
    capacity_ = 0;
}

void OutlineSegments::prepare(const GpuMesh& mesh) {
    if (!extract_program_) extract_program_ = build_program({{GL_COMPUTE_SHADER, "outline_extract.comp"}});
    if (!link_program_) link_program_ = build_program({{GL_COMPUTE_SHADER, "outline_link.comp"}});
    if (commands_) return;

    // What the shaders read through one binding each must fit one storage block: the edges'
    // keys (EDGE for an animated mesh, which a pose also reads its vertices through) and the
    // vertices' end table. The EVOs are a texture buffer, whose limit is in texels.
    const size_t limit = size_t(std::max(max_storage_block_bytes_, 0));
    const size_t edges = mesh.edge_count, welded = mesh.welded_vertex_count;
    const size_t needs[] = {edges * (mesh.animated() ? 32 : 8), mesh.animated() ? welded * GpuMesh::kVertexStride : 0,
                            welded * kTableSize * sizeof(uint32_t)};
    for (size_t bytes : needs)
        if (bytes > limit)
            throw InternalError("the outline's segments need a storage buffer of " + std::to_string(bytes) +
                                " bytes, above this GL's limit of " + std::to_string(limit));
    if (edges * 6 > size_t(std::max(max_texture_buffer_texels_, 0)))
        throw InternalError("the outline's segments read " + std::to_string(edges * 6) +
                            " EVO texels, above this GL's texture buffer limit of " +
                            std::to_string(max_texture_buffer_texels_));

    // Room for a segment per edge, which no frame needs (the outline is a small part of the
    // edges) but which is safe; where GL's block limit is lower (128 MiB on llvmpipe: 2 million
    // edges) the buffer is capped there and the extraction drops what does not fit.
    const uint32_t fits = uint32_t(std::min<size_t>(limit / sizeof(ContourSegment), UINT32_MAX));
    capacity_ = std::min(mesh.edge_count, max_capacity_);
    if (capacity_ > fits) {
        note("outline segments: " + std::to_string(mesh.edge_count) + " edges could give as many segments; this GL " +
             "stores at most " + std::to_string(fits) + " per frame (a frame that finds more drops the rest)");
        capacity_ = fits;
    }
    GlBuffer segments = create_buffer(), links = create_buffer(), counts = create_buffer(), slots = create_buffer();
    buffer_storage_checked(segments.get(), std::max<size_t>(capacity_, 1) * sizeof(ContourSegment), nullptr, 0,
                           "the outline's segments");
    buffer_storage_checked(links.get(), std::max<size_t>(capacity_, 1) * kLinksBytes, nullptr, 0,
                           "the outline's segment links");
    buffer_storage_checked(counts.get(), std::max<size_t>(welded, 1) * sizeof(uint32_t), nullptr, 0,
                           "the outline's ends per vertex");
    // Zero once; outline_link.comp leaves it zero after every frame.
    glClearNamedBufferData(counts.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    buffer_storage_checked(slots.get(), std::max<size_t>(welded, 1) * kTableSize * sizeof(uint32_t), nullptr, 0,
                           "the outline's end table");
    GlBuffer commands = create_buffer();
    glNamedBufferStorage(commands.get(), sizeof(kEmptyCommands), kEmptyCommands, GL_DYNAMIC_STORAGE_BIT);
    if (mesh.evos) {
        GLuint texture = 0;
        glCreateTextures(GL_TEXTURE_BUFFER, 1, &texture);
        evo_texels_ = GlTexture(texture);
        glTextureBuffer(texture, GL_RGB32F, mesh.evos.get());
    }
    check_gl("making the outline's segment buffers");
    segments_ = std::move(segments);
    links_ = std::move(links);
    end_counts_ = std::move(counts);
    end_slots_ = std::move(slots);
    commands_ = std::move(commands);  // last: it says the rest is made
}

void OutlineSegments::extract(const GpuMesh& mesh, const FrameBlock& /*frame: read by the shaders*/,
                              const OutlineSettings& settings) {
    prepare(mesh);
    glNamedBufferSubData(commands_.get(), 0, sizeof(kEmptyCommands), kEmptyCommands);
    if (mesh.edge_count == 0 || !mesh.evos) return;

    // The rule exactly as the fins set it up; a posed mesh is read through EDGE (prepare()
    // checked that it fits), so its EVOs need not be built again for the pose.
    const bool posed = mesh.animation.posed;
    FinBlock rule;
    set_up_fin_rule(mesh, settings, size_t(std::max(max_storage_block_bytes_, 0)), posed, rule);
    rule_uniforms_.upload(rule);
    OutlineSegmentsBlock block;
    block.capacity = capacity_;
    block.key_stride = mesh.animated() ? 8 : 2;
    block.phase = 0;
    uniforms_.upload(block);

    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEvoEdgesBinding,
                     (mesh.animated() ? mesh.animation.edges : mesh.edge_vertices).get());
    glBindTextureUnit(kEvoUnit, evo_texels_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSegmentsBinding, segments_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCommandsBinding, commands_.get());
    glUseProgram(extract_program_.get());
    glDispatchCompute(compute_groups(mesh.edge_count, kGroupSize, kMaxExtractGroups), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);

    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLinksBinding, links_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEndCountsBinding, end_counts_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEndSlotsBinding, end_slots_.get());
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, commands_.get());
    glUseProgram(link_program_.get());
    glDispatchComputeIndirect(kLinkDispatchOffset);  // phase 0: the ends into their vertices' tables
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    uniforms_.update(offsetof(OutlineSegmentsBlock, phase), uint32_t(1));
    glDispatchComputeIndirect(kLinkDispatchOffset);  // phase 1: pairs at each vertex, the table zeroed
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
    // For the chain stage's shaders and indirect draws, and for read_back().
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

OutlineSegments::ReadBack OutlineSegments::read_back() const {
    ReadBack out;
    if (!commands_) return out;  // never extracted
    GLuint command[4] = {};
    glGetNamedBufferSubData(commands_.get(), 0, sizeof(command), command);
    out.found = command[0] / 6;  // six vertices a segment's quad
    const uint32_t stored = std::min(out.found, capacity_);
    out.segments.resize(stored);
    out.links.resize(stored);
    if (stored > 0) {
        glGetNamedBufferSubData(segments_.get(), 0, GLsizeiptr(stored * sizeof(ContourSegment)), out.segments.data());
        glGetNamedBufferSubData(links_.get(), 0, GLsizeiptr(stored * kLinksBytes), out.links.data());
    }
    static_assert(sizeof(Links) == kLinksBytes, "a uvec2 per segment");
    check_gl("reading the outline's segments back");
    return out;
}

}  // namespace inkfin
