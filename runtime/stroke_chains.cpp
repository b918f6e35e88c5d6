#include "stroke_chains.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>

#include "gl_check.h"
#include "notes.h"
#include "shader_program.h"

namespace inkfin {

namespace {

// Storage-buffer binding points of the chain shaders (chain_common.glsl and the shaders' own).
enum Binding : GLuint {
    kSegments = 0,
    kLinks = 1,
    kCount = 2,
    kNodes = 3,  // also chain_args.comp's arguments
    kJumpFrom = 4,
    kJumpTo = 5,
    kHeads = 6,
    kVotes = 7,
    kPrevious = 8,
    kStrokes = 9,
};
// Texture units.
constexpr GLuint kDepthUnit = 0, kIdsUnit = 1, kStrokeUnit = 2;
// chain_args.comp's Arguments: 3 uints of groups, 4 of the id lines' draw, then 3 per round.
constexpr size_t kFirstRoundArgument = 7;

constexpr size_t kNodeBytes = 80, kJumpBytes = 48, kHeadBytes = 48, kVoteBytes = 16;
// Window depth a stroke point may lie behind the surface drawn at its pixels and still be seen:
// the fill is pushed back by its polygon offset, so points on the surface are in front anyway.
constexpr float kDepthTolerance = 2e-4f;
// The buffers' first size, in segments: more than most views of most meshes find.
constexpr uint32_t kFirstSegments = 1u << 14;
// An open stroke's point rises to the full width over this many line widths.
constexpr float kEndTaperWidths = 3.0f;
// Width variation (pressure) changes over this many line widths of s, as the unchained strokes'.
constexpr float kTaperPeriodWidths = 6.0f;

GlBuffer storage(size_t bytes, const char* what) {
    GlBuffer buffer = create_buffer();
    buffer_storage_checked(buffer.get(), std::max<size_t>(bytes, 16), nullptr, 0, what);
    return buffer;
}

}  // namespace

void StrokeChains::attach(uint32_t capacity) {
    // The largest per-node buffer (a stroke record, 64 bytes, two nodes a segment) must fit one
    // storage block.
    GLint block_bytes = 0;
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block_bytes);
    const size_t fits = size_t(std::max(block_bytes, 0)) / (2 * sizeof(StrokeRecord));
    most_segments_ = uint32_t(std::min<size_t>({capacity, kMaxSegments, fits}));
    arguments_ = create_buffer();
    glNamedBufferStorage(arguments_.get(), GLsizeiptr((kFirstRoundArgument + 3 * kJumpRounds) * sizeof(GLuint)), nullptr, 0);
    empty_vertex_array_ = create_vertex_array();
    told_capped_ = false;
    uint32_t first = kFirstSegments;
    // Test seam: INKFIN_TEST_CHAIN_SEGMENTS=N starts the buffers at N segments, so a test can
    // make a small mesh's frame grow them.
    if (const char* forced = std::getenv("INKFIN_TEST_CHAIN_SEGMENTS")) first = uint32_t(std::strtoul(forced, nullptr, 10));
    reserve(std::min(most_segments_, std::max(first, 1u)));
}

void StrokeChains::reserve(uint32_t segments) {
    capacity_ = segments;
    const size_t nodes = 2 * size_t(std::max<uint32_t>(capacity_, 1));
    node_buffer_ = storage(nodes * kNodeBytes, "the stroke chains' nodes");
    jumps_[0] = storage(nodes * kJumpBytes, "the stroke chains' ranking");
    jumps_[1] = storage(nodes * kJumpBytes, "the stroke chains' ranking");
    heads_ = storage(nodes * kHeadBytes, "the stroke chains' heads");
    votes_ = storage(nodes * kVoteBytes, "the stroke chains' votes");
    for (History& h : history_) h.records = storage(nodes * sizeof(StrokeRecord), "the strokes");
    forget();
}

void StrokeChains::build_programs() {
    if (args_) return;
    auto compute = [](const char* name) { return build_program({{GL_COMPUTE_SHADER, name}}); };
    args_ = compute("chain_args.comp");
    nodes_ = compute("chain_nodes.comp");
    rank_ = compute("chain_rank.comp");
    length_ = compute("chain_length.comp");
    vote_ = compute("chain_vote.comp");
    support_ = compute("chain_support.comp");
    final_ = compute("chain_final.comp");
    joints_ = compute("chain_joints.comp");
    stroke_ = build_program({{GL_VERTEX_SHADER, "chain_stroke.vert"}, {GL_FRAGMENT_SHADER, "chain_stroke.frag"}});
    ids_ = build_program({{GL_VERTEX_SHADER, "chain_ids.vert"}, {GL_FRAGMENT_SHADER, "chain_ids.frag"}});
}

// The ids picture the next frame votes from, the picture's size (a new size starts afresh).
void StrokeChains::make_history(int width, int height) {
    if (history_[0].ids && width == history_width_ && height == history_height_) return;
    for (History& h : history_) {
        GLuint name = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &name);
        h.ids = GlTexture(name);
        glTextureStorage2D(name, 1, GL_R32UI, width, height);
        // One level: without these filters the texture is incomplete and reads as 0.
        glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glCreateFramebuffers(1, &name);
        h.framebuffer = GlFramebuffer(name);
        glNamedFramebufferTexture(name, GL_COLOR_ATTACHMENT0, h.ids.get(), 0);
    }
    history_width_ = width;
    history_height_ = height;
    forget();
}

void StrokeChains::dispatch(GLuint program, int round) {
    glUseProgram(program);
    // chain_args.comp's Arguments: the stage's group count first, each round's after the lines'.
    glDispatchComputeIndirect(round < 0 ? 0 : GLintptr((kFirstRoundArgument + 3 * size_t(round)) * sizeof(GLuint)));
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    gl_calls_ += 3;
}

void StrokeChains::draw(const ChainInput& input, const ChainLook& look, GLuint stroke_texture, GLuint depth,
                        int viewport_x, int viewport_y, int width, int height) {
    if (input.capacity == 0) return;
    build_programs();
    make_history(width, height);
    gl_calls_ = 0;
    // The buffers grow to what the frames find (a mesh's possible segments are far more than
    // any view shows): one 4-byte read of the extraction's count, the pass's one wait for the GPU.
    GLuint found_vertices = 0;
    glGetNamedBufferSubData(input.draw_command, 0, sizeof(found_vertices), &found_vertices);
    gl_calls_ += 1;
    const uint32_t found = std::min(found_vertices / 6, input.capacity);
    if (found > capacity_ && capacity_ < most_segments_)
        reserve(uint32_t(std::min<size_t>(most_segments_, std::max<size_t>(found + found / 4, 2 * size_t(capacity_)))));
    if (found > capacity_ && !told_capped_) {
        note("chained strokes: a frame found " + std::to_string(found) + " segments, more than the " +
             std::to_string(capacity_) + " this GL's storage blocks hold; the rest are not drawn (--strokes segments draws them)");
        told_capped_ = true;
    }
    last_draw_command_ = input.draw_command;
    last_segments_capacity_ = std::min(input.capacity, capacity_);
    viewport_x_ = viewport_x;
    viewport_y_ = viewport_y;

    ChainBlock block;
    block.viewport_origin = glm::vec2(float(viewport_x), float(viewport_y));
    block.min_stroke = look.min_stroke_px;
    block.half_width = 0.5f * look.line_width_px;
    block.stroke_period = std::max(look.stroke_period_px, 1e-3f);
    block.taper = look.taper;
    block.taper_period = kTaperPeriodWidths * look.line_width_px;
    block.depth_tolerance = kDepthTolerance;
    block.capacity = last_segments_capacity_;
    // What this frame reads and writes (History): a still frame repeats the last one.
    const bool repeat = look.still && written_ >= 0;
    const int source = repeat ? read_ : written_;
    int output = written_;
    if (!repeat)
        for (output = 0; output == written_ || output == read_; ++output) {
        }
    block.has_previous = source >= 0 ? 1 : 0;
    block.has_depth = depth ? 1 : 0;
    block.end_taper_px = std::max(kEndTaperWidths * look.line_width_px, 1e-3f);
    block.still = look.still ? 1 : 0;
    // Test seam: INKFIN_TEST_COUNT_INK=1 draws each stroke fragment as a quarter taken off the
    // target (reverse-subtract blending), so a pixel inked twice shows darker than one inked once.
    const char* count_ink = std::getenv("INKFIN_TEST_COUNT_INK");
    block.count_ink = count_ink && std::string(count_ink) == "1" ? 1 : 0;
    uniforms_.upload(block);
    gl_calls_ += 2;

    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSegments, input.segments);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLinks, input.links);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCount, input.draw_command);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kNodes, arguments_.get());
    glUseProgram(args_.get());
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    gl_calls_ += 7;

    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, arguments_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kNodes, node_buffer_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kHeads, heads_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kVotes, votes_.get());
    // Without an input the shaders read nothing from these; bound so nothing is left unbound.
    const History& in = history_[source >= 0 ? source : output];
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPrevious, in.records.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStrokes, history_[output].records.get());
    glBindTextureUnit(kIdsUnit, in.ids.get());
    glBindTextureUnit(kDepthUnit, depth);
    gl_calls_ += 8;

    // Each round reads jumps_[from] and writes the other; chain_nodes.comp writes jumps_[0].
    int from = 1;
    auto bind_jumps = [&] {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kJumpFrom, jumps_[from].get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kJumpTo, jumps_[1 - from].get());
        gl_calls_ += 2;
    };
    auto round = [&](GLuint program, int index) {
        bind_jumps();
        dispatch(program, index);
        from = 1 - from;
    };
    round(nodes_.get(), -1);
    for (int i = 0; i < kJumpRounds; ++i) round(rank_.get(), i);
    bind_jumps();  // chain_length.comp reads the last round's
    dispatch(length_.get());
    dispatch(vote_.get());
    dispatch(support_.get());
    dispatch(final_.get());
    dispatch(joints_.get());
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    gl_calls_ += 1;

    // The strokes, over what is drawn (no depth test: visibility was decided on the centre line).
    GLboolean depth_test = glIsEnabled(GL_DEPTH_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    const bool soft = [] {
        GLint samples = 0;
        glGetIntegerv(GL_SAMPLES, &samples);
        return samples > 1;
    }();
    if (soft) glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    if (block.count_ink) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
        glBlendFunc(GL_ONE, GL_ONE);
    }
    glBindTextureUnit(kStrokeUnit, stroke_texture);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kStrokes, history_[output].records.get());
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, input.draw_command);
    glUseProgram(stroke_.get());
    glBindVertexArray(empty_vertex_array_.get());
    glDrawArraysIndirect(GL_TRIANGLES, nullptr);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    if (block.count_ink) {
        glDisable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
    }
    gl_calls_ += 12;

    // The ids picture for the next frame's vote: the seen centre lines, one pixel wide.
    GLint drawn_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawn_framebuffer);
    GLint old_viewport[4];
    glGetIntegerv(GL_VIEWPORT, old_viewport);
    const GLuint zero[4] = {0, 0, 0, 0};
    glClearNamedFramebufferuiv(history_[output].framebuffer.get(), GL_COLOR, 0, zero);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, history_[output].framebuffer.get());
    glViewport(0, 0, width, height);
    // chain_ids.vert maps window pixels through the picture's origin onto this 0, 0 viewport.
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, arguments_.get());
    glUseProgram(ids_.get());
    glDrawArraysIndirect(GL_LINES, reinterpret_cast<const void*>(3 * sizeof(GLuint)));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawn_framebuffer));
    glViewport(old_viewport[0], old_viewport[1], old_viewport[2], old_viewport[3]);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
    glDepthMask(GL_TRUE);
    if (depth_test) glEnable(GL_DEPTH_TEST);
    gl_calls_ += 14;
    check_gl("drawing the stroke chains");

    if (!repeat) {
        read_ = written_;
        written_ = output;
    }
}

std::vector<DrawnStroke> StrokeChains::read_strokes() const {
    std::vector<DrawnStroke> strokes;
    if (!last_draw_command_) return strokes;
    GLuint command[4] = {};
    glGetNamedBufferSubData(last_draw_command_, 0, sizeof(command), command);
    const uint32_t segments = std::min(command[0] / 6, last_segments_capacity_);
    std::vector<StrokeRecord> records(2 * size_t(segments));
    if (!records.empty() && written_ >= 0)
        glGetNamedBufferSubData(history_[written_].records.get(), 0, GLsizeiptr(records.size() * sizeof(StrokeRecord)),
                                records.data());
    check_gl("reading the strokes back");
    // Each chain's nodes in order along it: grouped by head, sorted by their distance from it.
    std::map<uint32_t, std::vector<const StrokeRecord*>> chains;
    for (const StrokeRecord& r : records)
        if (r.info.x & glsl::kDrawn) chains[r.info.y].push_back(&r);
    const float top = float(viewport_y_ + history_height_);
    auto point = [&](float x, float y, float s, bool seen) {
        return DrawnStroke::Point{x - float(viewport_x_), top - y, s, seen};
    };
    for (auto& [head, nodes] : chains) {
        std::sort(nodes.begin(), nodes.end(),
                  [](const StrokeRecord* a, const StrokeRecord* b) { return a->param.w < b->param.w; });
        DrawnStroke stroke;
        stroke.closed = nodes.front()->info.x & glsl::kClosed;
        for (const StrokeRecord* r : nodes)
            stroke.points.push_back(point(r->ends.x, r->ends.y, r->param.x, r->info.x & glsl::kSeenStart));
        if (!stroke.closed) {
            const StrokeRecord* last = nodes.back();
            stroke.points.push_back(point(last->ends.z, last->ends.w, last->param.y, last->info.x & glsl::kSeenEnd));
        }
        strokes.push_back(std::move(stroke));
    }
    return strokes;
}

}  // namespace inkfin
