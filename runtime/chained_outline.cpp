#include "chained_outline.h"

namespace inkfin {

ChainedOutline::ChainedOutline() : stroke_(load_stroke_texture()) {}

void ChainedOutline::attach(const GpuMesh& mesh) {
    segments_.attach(mesh);
    chains_ = StrokeChains();
    attached_ = false;
    drawn_ = false;
}

void ChainedOutline::draw(const GpuMesh& mesh, const FrameBlock& frame, const OutlineSettings& outline,
                          const ChainLook& look, GLuint depth, int viewport_x, int viewport_y) {
    if (mesh.edge_count == 0) return;
    segments_.prepare(mesh);
    segments_.extract(mesh, frame, outline);
    if (!attached_) {
        chains_.attach(segments_.capacity());
        attached_ = true;
    }
    chains_.draw({segments_.segments(), segments_.links(), segments_.draw_command(), segments_.capacity()}, look,
                 stroke_.texture.get(), depth, viewport_x, viewport_y, int(frame.viewport.x), int(frame.viewport.y));
    drawn_ = true;
}

}  // namespace inkfin
