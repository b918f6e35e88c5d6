#include "pass_contour.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <glm/geometric.hpp>

#include "inkfin/failure.h"
#include "notes.h"
#include "gl_check.h"
#include "shader_program.h"

namespace inkfin {

namespace {

constexpr GLuint kExtractGroupSize = 64;  // local_size_x of both compute shaders
// The shader loops over triangles with a grid stride, so this many groups cover any mesh.
constexpr GLuint kMaxExtractGroups = 4096;
// As the fins' (pass_outline.cpp): the fill's polygon offset does the real work.
constexpr float kStrokeDepthBias = 1e-4f;
// Width variation (--line-taper) changes over this many line widths of stroke.
constexpr float kTaperPeriodWidths = 6.0f;
// The smooth silhouette is drawn on the curved (PN) surface as this many pieces per triangle:
// a piece then spans a few degrees of a coarse mesh's curvature, so its chord is within a
// fraction of a pixel of the curve (at most kMaxPieces in contour_extract.comp).
constexpr uint32_t kSilhouettePieces = 4;

// glDrawArraysIndirect's command, reset before each extraction: no segments, one instance.
constexpr GLuint kEmptyDrawCommand[4] = {0, 1, 0, 0};

// Two unit axes perpendicular to `axis`: the plane in which the stroke parameter is an angle.
void perpendicular_axes(glm::vec3 axis, glm::vec3& x, glm::vec3& y) {
    const glm::vec3 helper = std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    x = glm::normalize(glm::cross(helper, axis));
    y = glm::cross(axis, x);
}

}  // namespace

uint32_t ContourPass::pieces_per_triangle() const {
    return kind_ == ContourKind::silhouette ? kSilhouettePieces : 1;
}

ContourPass::ContourPass(ContourKind kind) : kind_(kind), stroke_(load_stroke_texture()) {
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_storage_block_bytes_);
}

void ContourPass::attach(const GpuMesh& mesh) {
    empty_vertex_array_ = create_vertex_array();
    // A linear function crosses zero at most once in a triangle: one segment per triangle at most.
    capacity_ = mesh.triangle_count * pieces_per_triangle();
    // The buffers are made by prepare(), when the pass is first asked for: the silhouette's is
    // 256 bytes per triangle, which a frame without the pass should not allocate (and the
    // driver zero) at every load.
    segments_ = {};
    vertex_values_ = {};
    draw_command_ = {};
    triangle_segments_ = {};
    links_ = {};
    chains_ = StrokeChains();
    drew_chained_ = false;
    chains_attached_ = false;
}

void ContourPass::create_buffers(const GpuMesh& mesh) {
    segments_ = create_buffer();
    try {
        buffer_storage_checked(segments_.get(), std::max<size_t>(capacity_, 1) * sizeof(ContourSegment), nullptr, 0,
                               "the stroke segments");
    } catch (...) {
        segments_ = GlBuffer();
        throw;
    }
    vertex_values_ = create_buffer();
    glNamedBufferStorage(vertex_values_.get(), GLsizeiptr(std::max<size_t>(mesh.vertex_count, 1) * sizeof(float)),
                         nullptr, 0);
    draw_command_ = create_buffer();
    glNamedBufferStorage(draw_command_.get(), sizeof(kEmptyDrawCommand), kEmptyDrawCommand, GL_DYNAMIC_STORAGE_BIT);
    triangle_segments_ = create_buffer();
    buffer_storage_checked(triangle_segments_.get(), std::max<size_t>(mesh.triangle_count, 1) * sizeof(uint32_t),
                           nullptr, 0, "the triangles' stroke segments");
    links_ = create_buffer();
    buffer_storage_checked(links_.get(), std::max<size_t>(capacity_, 1) * 2 * sizeof(uint32_t), nullptr, 0,
                           "the stroke segments' links");
}

void ContourPass::prepare(const GpuMesh& mesh) {
    const size_t limit = size_t(std::max(max_storage_block_bytes_, 0));
    const size_t needs[] = {size_t(mesh.vertex_count) * GpuMesh::kVertexStride, size_t(mesh.triangle_count) * 12};
    for (size_t bytes : needs)
        if (bytes > limit)
            throw InternalError("the surface strokes need a storage buffer of " + std::to_string(bytes) +
                                " bytes, above this GL's limit of " + std::to_string(limit));
    if (!segments_) {
        // Room for a segment from every triangle is what no frame needs (a line crosses a small
        // fraction of them) but what is safe; where GL's block limit is lower (128 MiB on
        // llvmpipe: about 500,000 triangles of smooth silhouette), the buffer is capped there and
        // the shaders drop what does not fit.
        size_t segment_limit = limit;
        // Test seam: INKFIN_TEST_SEGMENT_LIMIT=BYTES lowers the segment buffer's limit, so the
        // render tests can show on a small mesh what a capped buffer does on a huge one.
        if (const char* forced = std::getenv("INKFIN_TEST_SEGMENT_LIMIT"))
            segment_limit = std::min<size_t>(limit, size_t(std::strtoull(forced, nullptr, 10)));
        const uint32_t fits = uint32_t(std::min<size_t>(segment_limit / sizeof(ContourSegment), UINT32_MAX));
        if (capacity_ > fits) {
            note(std::string(kind_ == ContourKind::shadow ? "shadow" : "smooth-silhouette") + ": " +
                 std::to_string(mesh.triangle_count) + " triangles could give " + std::to_string(capacity_) +
                 " segments; this GL stores at most " + std::to_string(fits) +
                 " per frame (a frame that finds more drops the rest)");
            capacity_ = fits;
        }
        create_buffers(mesh);
    }
    if (!values_program_) values_program_ = build_program({{GL_COMPUTE_SHADER, "contour_vertex_values.comp"}});
    if (!extract_program_) extract_program_ = build_program({{GL_COMPUTE_SHADER, "contour_extract.comp"}});
    if (!link_program_) link_program_ = build_program({{GL_COMPUTE_SHADER, "contour_link.comp"}});
    if (!stroke_program_)
        stroke_program_ = build_program({{GL_VERTEX_SHADER, "contour_stroke.vert"},
                                         {GL_FRAGMENT_SHADER, "contour_stroke.frag"}});
}

void ContourPass::extract(const GpuMesh& mesh) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, mesh.vertices.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, vertex_values_.get());
    glUseProgram(values_program_.get());
    glDispatchCompute(compute_groups(mesh.vertex_count, kExtractGroupSize, kMaxExtractGroups), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    glNamedBufferSubData(draw_command_.get(), 0, sizeof(kEmptyDrawCommand), kEmptyDrawCommand);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh.triangles.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, segments_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, draw_command_.get());
    // Without boundaries nothing reads binding 5; the values stand in so it is never unbound.
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5,
                     mesh.triangle_boundary_edges ? mesh.triangle_boundary_edges.get() : vertex_values_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, triangle_segments_.get());
    glUseProgram(extract_program_.get());
    glDispatchCompute(compute_groups(mesh.triangle_count, kExtractGroupSize, kMaxExtractGroups), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
}

void ContourPass::link(const GpuMesh& mesh) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, mesh.triangles.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, segments_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, triangle_segments_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, mesh.triangle_neighbours.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, links_.get());
    glUseProgram(link_program_.get());
    glDispatchCompute(compute_groups(mesh.triangle_count, kExtractGroupSize, kMaxExtractGroups), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void ContourPass::draw(const GpuMesh& mesh, const FrameBlock& frame, const ContourSettings& settings) {
    if (mesh.triangle_count == 0 || !mesh.vertices || !mesh.triangles) return;
    prepare(mesh);

    // One block for the value, extraction and stroke programs, uploaded before the first runs.
    const bool shadow = kind_ == ContourKind::shadow;
    ContourBlock block;
    block.kind = shadow ? 0 : 1;
    block.vertex_count = mesh.vertex_count;
    block.triangle_count = mesh.triangle_count;
    const glm::vec3 axis = shadow ? frame.light_world
                                  : (frame.ortho ? frame.toward_viewer : glm::normalize(frame.eye - mesh.center));
    block.param_center = mesh.center;
    perpendicular_axes(axis, block.param_axis_x, block.param_axis_y);
    block.pieces = int32_t(pieces_per_triangle());
    block.has_boundary = mesh.triangle_boundary_edges ? 1 : 0;
    block.capacity = capacity_;
    block.half_width = 0.5f * settings.line_width_px;
    block.depth_bias = kStrokeDepthBias;
    // Pixels per radian of the stroke parameter: the model's radius on screen at its center.
    const glm::vec4 c0 = frame.view_projection * glm::vec4(mesh.center, 1.0f);
    const glm::vec4 c1 = frame.view_projection * glm::vec4(mesh.center + mesh.radius * frame.camera_right, 1.0f);
    const float radius_px = std::abs(c1.x / c1.w - c0.x / c0.w) * 0.5f * frame.viewport.x;
    block.param_scale = std::max(radius_px, 1.0f);
    block.stroke_period = stroke_.aspect * settings.line_width_px;
    block.taper = settings.taper;
    block.taper_period = kTaperPeriodWidths * settings.line_width_px;
    uniforms_.upload(block);

    extract(mesh);

    drew_chained_ = settings.chained && mesh.triangle_neighbours;
    if (drew_chained_) {
        link(mesh);
        if (!chains_attached_) {
            chains_.attach(capacity_);
            chains_attached_ = true;
        }
        ChainLook look = settings.chain;
        look.stroke_period_px = block.stroke_period;
        chains_.draw({segments_.get(), links_.get(), draw_command_.get(), capacity_}, look, stroke_.texture.get(),
                     settings.depth, settings.viewport_x, settings.viewport_y, int(frame.viewport.x),
                     int(frame.viewport.y));
        return;
    }

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);  // strokes do not hide each other or what later passes draw
    if (frame.soft_edges) glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glBindTextureUnit(0, stroke_.texture.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, segments_.get());
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, draw_command_.get());
    glUseProgram(stroke_program_.get());
    glBindVertexArray(empty_vertex_array_.get());
    glDrawArraysIndirect(GL_TRIANGLES, nullptr);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glDepthMask(GL_TRUE);
}

uint32_t ContourPass::segment_count() const {
    if (!draw_command_) return 0;
    GLuint command[4] = {};
    glGetNamedBufferSubData(draw_command_.get(), 0, sizeof(command), command);
    return std::min(command[0] / 6, capacity_);  // six vertices a segment's quad
}

std::vector<DrawnStroke> ContourPass::read_strokes() const {
    return drew_chained_ ? chains_.read_strokes() : std::vector<DrawnStroke>{};
}

std::vector<ContourSegment> ContourPass::read_segments() const {
    if (!draw_command_) return {};  // never drawn
    const uint32_t count = segment_count();
    std::vector<ContourSegment> segments(count);
    if (count > 0)
        glGetNamedBufferSubData(segments_.get(), 0, GLsizeiptr(count * sizeof(ContourSegment)), segments.data());
    check_gl("reading the stroke segments back");
    return segments;
}

}  // namespace inkfin
