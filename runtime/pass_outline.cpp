#include "pass_outline.h"

#include <algorithm>
#include <string>
#include <vector>

#include "inkfin/failure.h"
#include "fin_mode_choice.h"
#include "gl_check.h"
#include "shader_program.h"

namespace inkfin {

FinMode default_fin_mode() {
    const GLubyte* renderer = glGetString(GL_RENDERER);
    return fin_mode_for_renderer(renderer ? reinterpret_cast<const char*>(renderer) : "");
}

namespace {

constexpr size_t kPaperCornerBytes = 19 * sizeof(float);  // the EVO and its corner index
constexpr size_t kPaperBytesPerEdge = 4 * kPaperCornerBytes + 6 * sizeof(uint32_t);
// NDC depth (a 20000th of the range the near and far planes span around the model). The fill's
// polygon offset does the real work, as it scales with the surface's slope; this only settles
// exact ties between a fin and the faces of its own edge.
constexpr float kFinDepthBias = 1e-4f;
constexpr GLuint kExpandGroupSize = 64;  // local_size_x of paper_expand.comp
// Pulled fins are drawn in batches of this many edges, each with its range of the EVO section
// bound and one shared index pattern (4e + {3, 0, 2, 2, 0, 1}): a fixed 192 KiB whatever the mesh.
// Batch and slice sizes keep every range offset a multiple of 256 bytes, the largest storage
// buffer offset alignment GL allows an implementation to ask for.
constexpr uint32_t kPulledBatchEdges = 8192;
// The paper layout is built in slices of this many edges: 10 MB of corners, under the 16 MiB
// storage block every GL 4.3 or newer allows.
constexpr uint32_t kPaperSliceEdges = 32768;
static_assert(kPulledBatchEdges * GpuMesh::kEvoStride % 256 == 0, "range offsets must stay aligned");
static_assert(kPaperSliceEdges * GpuMesh::kEvoStride % 256 == 0, "range offsets must stay aligned");
static_assert(kPaperSliceEdges * 4 * 19 * sizeof(float) % 256 == 0, "range offsets must stay aligned");
static_assert(kPaperSliceEdges * 6 * sizeof(uint32_t) % 256 == 0, "range offsets must stay aligned");
constexpr uint32_t kCornerOfVertex[6] = {3, 0, 2, 2, 0, 1};  // the geometry shader's split

void describe_evo_attributes(GLuint vao, GLuint buffer, GLsizei stride) {
    glVertexArrayVertexBuffer(vao, 0, buffer, 0, stride);
    for (GLuint field = 0; field < 6; ++field) {
        glEnableVertexArrayAttrib(vao, field);
        glVertexArrayAttribFormat(vao, field, 3, GL_FLOAT, GL_FALSE, field * 3 * sizeof(float));
        glVertexArrayAttribBinding(vao, field, 0);
    }
}

}  // namespace

OutlinePass::OutlinePass() : stroke_(load_stroke_texture()) {
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_storage_block_bytes_);
}

size_t OutlinePass::extra_bytes(FinMode mode, uint32_t edge_count) {
    switch (mode) {
    case FinMode::paper: return size_t(edge_count) * kPaperBytesPerEdge;
    case FinMode::pulled: return size_t(kPulledBatchEdges) * 6 * sizeof(uint32_t);
    case FinMode::geometry: break;
    }
    return 0;
}

void OutlinePass::check_storage_limit(size_t bytes, const char* what) const {
    if (bytes > size_t(std::max(max_storage_block_bytes_, 0)))
        throw InternalError(std::string(what) + " needs a storage buffer of " + std::to_string(bytes) +
                            " bytes, above this GL's limit of " + std::to_string(max_storage_block_bytes_) +
                            "; try --fins geometry");
}

const GlProgram& OutlinePass::program_for(FinMode mode) {
    switch (mode) {
    case FinMode::paper:
        if (!paper_program_)
            paper_program_ = build_program({{GL_VERTEX_SHADER, "fin_paper.vert"}, {GL_FRAGMENT_SHADER, "fin.frag"}});
        return paper_program_;
    case FinMode::pulled:
        if (!pulled_program_)
            pulled_program_ = build_program({{GL_VERTEX_SHADER, "fin_pulled.vert"}, {GL_FRAGMENT_SHADER, "fin.frag"}});
        return pulled_program_;
    case FinMode::geometry:
        break;
    }
    if (!geometry_program_)
        geometry_program_ = build_program({{GL_VERTEX_SHADER, "fin_geometry.vert"},
                                           {GL_GEOMETRY_SHADER, "fin_geometry.geom"},
                                           {GL_FRAGMENT_SHADER, "fin.frag"}});
    return geometry_program_;
}

void OutlinePass::attach(const GpuMesh& mesh) {
    empty_vertex_array_ = create_vertex_array();
    evo_vertex_array_ = create_vertex_array();
    paper_vertex_array_ = GlVertexArray();
    paper_corners_ = GlBuffer();
    paper_indices_ = GlBuffer();
    pulled_pattern_ = GlBuffer();
    if (mesh.evos) describe_evo_attributes(evo_vertex_array_.get(), mesh.evos.get(), GpuMesh::kEvoStride);
}

void OutlinePass::build_paper_layout(const GpuMesh& mesh) {
    const size_t corner_bytes = size_t(mesh.edge_count) * 4 * kPaperCornerBytes;
    check_storage_limit(size_t(kPaperSliceEdges) * 4 * kPaperCornerBytes, "--fins paper (a slice of corners)");
    if (!expand_program_) expand_program_ = build_program({{GL_COMPUTE_SHADER, "paper_expand.comp"}});

    paper_corners_ = create_buffer();
    paper_indices_ = create_buffer();
    try {
        buffer_storage_checked(paper_corners_.get(), corner_bytes, nullptr, 0, "--fins paper (4 corners per edge; --fins pulled needs none)");
        buffer_storage_checked(paper_indices_.get(), size_t(mesh.edge_count) * 6 * sizeof(uint32_t), nullptr, 0,
                               "--fins paper (6 indices per edge)");
    } catch (...) {
        paper_corners_ = GlBuffer();  // not half built: the next prepare() tries again
        paper_indices_ = GlBuffer();
        throw;
    }
    expand_paper_layout(mesh);

    paper_vertex_array_ = create_vertex_array();
    const GLuint vao = paper_vertex_array_.get();
    describe_evo_attributes(vao, paper_corners_.get(), GLsizei(kPaperCornerBytes));
    glEnableVertexArrayAttrib(vao, 6);
    glVertexArrayAttribFormat(vao, 6, 1, GL_FLOAT, GL_FALSE, 18 * sizeof(float));
    glVertexArrayAttribBinding(vao, 6, 0);
    glVertexArrayElementBuffer(vao, paper_indices_.get());
    check_gl("building the paper fin layout");
}

void OutlinePass::expand_paper_layout(const GpuMesh& mesh) {
    glUseProgram(expand_program_.get());
    // A slice is 512 work groups, well inside the 65535 every GL allows.
    for (uint32_t first = 0; first < mesh.edge_count; first += kPaperSliceEdges) {
        const uint32_t count = std::min(kPaperSliceEdges, mesh.edge_count - first);
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 0, mesh.evos.get(), GLintptr(size_t(first) * GpuMesh::kEvoStride),
                          GLsizeiptr(size_t(count) * GpuMesh::kEvoStride));
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 1, paper_corners_.get(),
                          GLintptr(size_t(first) * 4 * kPaperCornerBytes), GLsizeiptr(size_t(count) * 4 * kPaperCornerBytes));
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 2, paper_indices_.get(),
                          GLintptr(size_t(first) * 6 * sizeof(uint32_t)), GLsizeiptr(size_t(count) * 6 * sizeof(uint32_t)));
        PaperExpandBlock slice;
        slice.first_edge = first;
        slice.edge_count = count;
        expand_uniforms_.upload(slice);
        glDispatchCompute((count + kExpandGroupSize - 1) / kExpandGroupSize, 1, 1);
    }
    glMemoryBarrier(GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_ELEMENT_ARRAY_BARRIER_BIT);
    paper_evos_serial_ = mesh.animation.evos_serial;
}

void OutlinePass::prepare(const GpuMesh& mesh, FinMode mode) {
    program_for(mode);
    if (mesh.edge_count == 0 || !mesh.evos) return;
    if (mode == FinMode::paper && !paper_corners_) build_paper_layout(mesh);
    // An animated mesh's EVOs change with its pose: its corners are expanded again.
    if (mode == FinMode::paper && paper_evos_serial_ != mesh.animation.evos_serial) expand_paper_layout(mesh);
    if (mode == FinMode::pulled) {
        check_storage_limit(size_t(kPulledBatchEdges) * GpuMesh::kEvoStride, "--fins pulled (a batch of EVOs)");
        if (!pulled_pattern_) {
            std::vector<uint32_t> pattern(size_t(kPulledBatchEdges) * 6);
            for (uint32_t e = 0; e < kPulledBatchEdges; ++e)
                for (int i = 0; i < 6; ++i) pattern[e * 6 + i] = e * 4 + kCornerOfVertex[i];
            pulled_pattern_ = create_buffer();
            glNamedBufferStorage(pulled_pattern_.get(), GLsizeiptr(pattern.size() * sizeof(uint32_t)), pattern.data(), 0);
            glVertexArrayElementBuffer(empty_vertex_array_.get(), pulled_pattern_.get());
        }
    }
}

bool OutlinePass::reads_posed_edges(const GpuMesh& mesh, FinMode mode) const {
    // Pulled and geometry fins read each corner's vertices through EDGE; paper fins need their
    // EVOs (they are expanded into corners). Both buffers are read whole by one binding.
    const size_t limit = size_t(std::max(max_storage_block_bytes_, 0));
    return mesh.animation.posed && mode != FinMode::paper && mesh.animation.edges &&
           size_t(mesh.edge_count) * 32 <= limit && size_t(mesh.animation.welded_count) * GpuMesh::kVertexStride <= limit;
}

bool OutlinePass::simplification_applies(const GpuMesh& mesh, float simplify) const {
    return fin_rule_simplifies(mesh, simplify, size_t(std::max(max_storage_block_bytes_, 0)));
}

void OutlinePass::draw(const GpuMesh& mesh, const FrameBlock& frame, const OutlineSettings& settings) {
    if (mesh.edge_count == 0 || !mesh.evos) return;
    prepare(mesh, settings.mode);

    const GLuint program = program_for(settings.mode).get();
    FinBlock block;
    set_up_fin_rule(mesh, settings, size_t(std::max(max_storage_block_bytes_, 0)), reads_posed_edges(mesh, settings.mode),
                    block);
    block.first_edge = 0;
    block.depth_bias = kFinDepthBias;
    block.stroke_period = stroke_.aspect * settings.line_width_px;
    uniforms_.upload(block);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);  // strokes do not hide each other or what later passes draw
    if (frame.soft_edges) glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glBindTextureUnit(0, stroke_.texture.get());
    glUseProgram(program);
    switch (settings.mode) {
    case FinMode::paper:
        glBindVertexArray(paper_vertex_array_.get());
        glDrawElements(GL_TRIANGLES, GLsizei(mesh.edge_count * 6), GL_UNSIGNED_INT, nullptr);
        break;
    case FinMode::pulled:
        glBindVertexArray(empty_vertex_array_.get());
        for (uint32_t first = 0; first < mesh.edge_count; first += kPulledBatchEdges) {
            const uint32_t count = std::min(kPulledBatchEdges, mesh.edge_count - first);
            glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 0, mesh.evos.get(), GLintptr(size_t(first) * GpuMesh::kEvoStride),
                              GLsizeiptr(size_t(count) * GpuMesh::kEvoStride));
            uniforms_.update(offsetof(FinBlock, first_edge), first);  // the batch's own
            glDrawElements(GL_TRIANGLES, GLsizei(count * 6), GL_UNSIGNED_INT, nullptr);
        }
        break;
    case FinMode::geometry:
        glBindVertexArray(evo_vertex_array_.get());
        glDrawArrays(GL_POINTS, 0, GLsizei(mesh.edge_count));
        break;
    }
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDepthMask(GL_TRUE);
}

}  // namespace inkfin
