// The outline drawn as strokes: the edges the fins' rule draws (silhouettes, boundaries, the
// creases) as linked segments on the GPU (outline_segments.h), ranked into chains and drawn as
// brush strokes by the same chain stage as the surface strokes (stroke_chains.h). What the
// outline pass draws when the strokes are chained; the fins (pass_outline.h) otherwise.
#pragma once

#include <vector>

#include "outline_segments.h"
#include "stroke_chains.h"
#include "stroke_texture.h"

namespace inkfin {

class ChainedOutline {
public:
    ChainedOutline();  // loads the brush; needs a current context
    void attach(const GpuMesh& mesh);
    // Extracts, links, ranks and draws this frame's outline strokes over the bound framebuffer.
    // `depth`: the frame's depth so far (DepthCopy), 0 for none.
    void draw(const GpuMesh& mesh, const FrameBlock& frame, const OutlineSettings& outline, const ChainLook& look,
              GLuint depth, int viewport_x, int viewport_y);
    std::vector<DrawnStroke> read_strokes() const { return drawn_ ? chains_.read_strokes() : std::vector<DrawnStroke>{}; }
    void forget() { chains_.forget(); }
    int gl_calls() const { return chains_.gl_calls(); }
    float stroke_period(float line_width_px) const { return stroke_.aspect * line_width_px; }

private:
    StrokeTexture stroke_;
    OutlineSegments segments_;
    StrokeChains chains_;
    bool attached_ = false;
    bool drawn_ = false;
};

}  // namespace inkfin
