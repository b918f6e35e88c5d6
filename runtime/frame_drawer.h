// One frame, whatever the context: the passes in order over one GpuMesh, drawn into the bound
// framebuffer from a camera. The library's Renderer (inkfin/render.h) is this and its size.
#pragma once

#include <optional>

#include "camera.h"
#include "gpu_mesh.h"
#include "chained_outline.h"
#include "coverage_mask.h"
#include "depth_copy.h"
#include "inkfin/render.h"
#include "normal_blend.h"
#include "pass_contour.h"
#include "pass_fill.h"
#include "pass_hatch.h"
#include "pass_marks.h"
#include "pass_outline.h"
#include "pass_timer.h"
#include "pose_stage.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

class FrameDrawer {
public:
    FrameDrawer();  // compiles the fill program, loads the stroke texture; needs a current context
    // Draws `mesh` from now on and hands back the one it replaces (empty the first time), so a
    // caller can put it back if the new one cannot be drawn.
    GpuMesh set_mesh(GpuMesh mesh);
    const GpuMesh& mesh() const { return mesh_; }

    // An animated mesh (format 1.4): the pose the next draws show (pose_stage.h), or the file's
    // rest pose again. Nothing for a still mesh at rest; a pose for a still mesh is a usage error.
    void pose(const anim::Pose& pose);
    void rest_pose();

    // Compiles and builds what drawing `settings` needs, so the first draw is only drawing.
    void prepare(const InkSettings& settings);
    struct Viewport {
        int x = 0, y = 0, width = 1, height = 1;
    };
    // Draws the selected passes into the bound framebuffer over `viewport` (set here), cleared
    // to the background first when `clear`. A multisampled framebuffer (GL_SAMPLES >= 2) gets
    // soft edges (alpha to coverage).
    void draw(const InkSettings& settings, const Camera& camera, Viewport viewport, bool clear);
    // The surface strokes' segments as the last draw extracted them (empty when not drawn).
    std::vector<ContourSegment> shadow_segments() const { return shadow_.read_segments(); }
    std::vector<ContourSegment> silhouette_segments() const { return silhouette_.read_segments(); }
    // The chained strokes as the last draw drew them (--dump-strokes; empty when not chained).
    std::vector<DrawnStroke> shadow_strokes() const { return shadow_.read_strokes(); }
    std::vector<DrawnStroke> silhouette_strokes() const { return silhouette_.read_strokes(); }
    std::vector<DrawnStroke> outline_strokes() const { return chained_outline_.read_strokes(); }
    // The GL calls the chain stage issued for each surface pass in the last draw (a test's
    // evidence that they do not grow with the mesh).
    int chain_gl_calls() const {
        return shadow_.chain_gl_calls() + silhouette_.chain_gl_calls() + chained_outline_.gl_calls();
    }

    // The simplification `settings` draws this mesh with (InkSettings::simplify).
    float simplify_amount(const InkSettings& settings) const;

    // The window's panel: each pass's GPU time (off by default), and how many stroke segments
    // the surface passes drew in the last frame (a read-back: for a display, not a draw loop).
    PassTimer& timer() { return timer_; }
    uint32_t stroke_segment_count() const;

private:
    GpuMesh mesh_;
    PassTimer timer_;
    PassSelection last_passes_;  // what the last draw drew (for stroke_segment_count)
    std::optional<InkSettings> last_look_;  // the last draw's, for the chained strokes' memory
    glm::mat4 last_view_projection_{0.0f};   // and its camera
    UniformBuffer<FrameBlock> frame_uniforms_;  // frame_block.glsl, uploaded at the start of draw()
    NormalBlend blend_;
    PoseStage pose_stage_;
    CoverageMask coverage_;  // drawn only for the outline's simplification rule
    DepthCopy depth_copy_;   // for the chained strokes' visibility
    bool told_simplify_note_ = false;  // why --simplify cannot apply is said once per mesh
    FillPass fill_;
    OutlinePass outline_;
    ChainedOutline chained_outline_;  // the outline when the strokes are chained
    ContourPass shadow_{ContourKind::shadow};
    ContourPass silhouette_{ContourKind::silhouette};
    MarksPass marks_;
    HatchPass hatch_;
};

}  // namespace inkfin
