// Strokes, not segments: the chain stage every line pass runs on the GPU each frame. A pass
// hands it its segments (contour_segment.glsl) and their links (which segment end continues
// which); the stage ranks the linked segments into chains by pointer jumping (a node per
// direction of each segment, both copies of every chain ranked at once, one kept), so each
// segment learns its chain, its arc length in pixels from the chain's start and the chain's
// length; it drops chains shorter than --min-stroke, carries each chain's brush parameter from
// the last frame's strokes (each node's match there, Kalnins et al. 2003), decides on the stroke's
// centre line which parts are seen, and draws each chain as one brush stroke with mitred joins.
// Nothing runs per segment on the CPU: a frame costs a fixed number of GL calls (kJumpRounds
// fixes the rounds) whatever the mesh size.
#pragma once

#include <cstdint>
#include <vector>

#include <epoxy/gl.h>

#include "gl_objects.h"
#include "glsl_types.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

// The chain stage's records, declared once for the shaders and C++ (shaders/chain_structs.glsl).
namespace glsl {
using uint = uint32_t;  // for the file's constants
#include "chain_structs.glsl"
}  // namespace glsl
using StrokeRecord = glsl::StrokeRecord;
static_assert(sizeof(StrokeRecord) == 64, "std430 lays the shader's StrokeRecord out in 64 bytes");


// One pass's input: its buffers, filled on the GPU this frame.
struct ChainInput {
    GLuint segments = 0;      // Segment[capacity]
    GLuint links = 0;         // uvec2[capacity]
    GLuint draw_command = 0;  // uint[4]: [0] = 6 * segments found (may pass the capacity)
    uint32_t capacity = 0;
};

struct ChainLook {
    float line_width_px = 4.0f;
    float min_stroke_px = 0.0f;
    float taper = 0.0f;          // --line-taper
    float stroke_period_px = 1.0f;
    bool still = false;  // the camera and the pose are the last frame's (seams do not heal)
};

// One drawn chain read back (--dump-strokes), points in the picture's pixels (origin top left).
struct DrawnStroke {
    struct Point {
        float x, y, s;
        bool seen;
    };
    bool closed = false;
    std::vector<Point> points;
};

class StrokeChains {
public:
    // Chains up to 2^kJumpRounds nodes long are ranked: more than any buffer holds. Each frame
    // dispatches them all, those past what its node count needs with no work (chain_args.comp).
    static constexpr int kJumpRounds = 24;
    // The stage's node ids fit 24 bits (the vote packs one with a quality).
    static constexpr uint32_t kMaxSegments = 1u << 23;

    // Up to `capacity` segments (the pass's buffer), and forgets the last frame (a new mesh). The
    // buffers start small and grow to what the frames find, up to that or the GL's block size.
    void attach(uint32_t capacity);
    // Ranks, votes and draws this frame's chains. `depth` is a single-sample copy of the frame's
    // depth so far (0: every point is seen); the viewport is the picture's, in window pixels.
    void draw(const ChainInput& input, const ChainLook& look, GLuint stroke_texture, GLuint depth, int viewport_x,
              int viewport_y, int width, int height);
    // Forgets the last frame's strokes: the next frame's brush starts afresh.
    void forget() { written_ = read_ = -1; }
    // The last draw's chains, read back (a test's and --dump-strokes' view).
    std::vector<DrawnStroke> read_strokes() const;
    // GL calls the last draw issued (the stage's own), for the test that they do not grow with the mesh.
    int gl_calls() const { return gl_calls_; }

private:
    void build_programs();
    void reserve(uint32_t segments);  // (re)makes the buffers for this many segments
    void make_history(int width, int height);
    void dispatch(GLuint program, int round = -1);  // round >= 0: that ranking round's group count

    uint32_t capacity_ = 0;       // segments the buffers hold now
    uint32_t most_segments_ = 0;  // what they may grow to
    bool told_capped_ = false;
    GlProgram args_, nodes_, rank_, length_, vote_, support_, final_, joints_, stroke_, ids_;
    GlBuffer node_buffer_, jumps_[2], heads_, votes_, arguments_;
    // A frame's strokes as the next frame reads them: its records and its ids picture. Three,
    // so that a still frame (ChainLook::still) reads what the last frame read and writes what
    // it wrote: it draws the last frame again, bit for bit, while a moving frame reads the last
    // frame's and writes the third.
    struct History {
        GlBuffer records;
        GlTexture ids;
        GlFramebuffer framebuffer;
    };
    History history_[3];
    int written_ = -1, read_ = -1;  // the last frame's output and input (-1: none)
    int history_width_ = 0, history_height_ = 0;
    int viewport_x_ = 0, viewport_y_ = 0;
    GlVertexArray empty_vertex_array_;
    UniformBuffer<ChainBlock> uniforms_;
    int gl_calls_ = 0;
    uint32_t last_segments_capacity_ = 0;
    GLuint last_draw_command_ = 0;
};

}  // namespace inkfin
