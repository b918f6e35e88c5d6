#include "frame_drawer.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "notes.h"

namespace inkfin {

FrameDrawer::FrameDrawer() = default;

namespace {

// Whether two looks draw the same surface strokes but for the camera and the animation's time:
// the chained strokes carry their brush from frame to frame only then. A changed look (the
// panel's sliders, keys) starts afresh, so that a look draws the same picture however it was
// reached, and the command --print-settings prints draws what the window shows.
bool same_strokes(const InkSettings& a, const InkSettings& b) {
    return a.light == b.light && a.alpha == b.alpha && a.line_width_px == b.line_width_px &&
           a.line_taper == b.line_taper && a.min_stroke_px == b.min_stroke_px &&
           a.chained_strokes == b.chained_strokes && a.ragged_amount == b.ragged_amount &&
           a.ragged_scale == b.ragged_scale && a.simplify == b.simplify && a.clip == b.clip &&
           a.passes.fill == b.passes.fill && a.passes.shadow == b.passes.shadow &&
           a.passes.smooth_silhouette == b.passes.smooth_silhouette && a.passes.outline == b.passes.outline &&
           a.creases == b.creases && a.crease_angle_deg == b.crease_angle_deg && a.background == b.background;
}

}  // namespace

GpuMesh FrameDrawer::set_mesh(GpuMesh mesh) {
    GpuMesh previous = std::move(mesh_);
    mesh_ = std::move(mesh);
    told_simplify_note_ = false;
    last_look_.reset();
    fill_.attach(mesh_);
    outline_.attach(mesh_);
    chained_outline_.attach(mesh_);
    shadow_.attach(mesh_);
    silhouette_.attach(mesh_);
    hatch_.attach(mesh_);
    coverage_.attach(mesh_);
    return previous;
}

float FrameDrawer::simplify_amount(const InkSettings& settings) const {
    if (mesh_.smoothed_levels == 0) return 0.0f;
    return settings.simplify.value_or(kDefaultSimplify);
}

void FrameDrawer::prepare(const InkSettings& settings) {
    if (settings.passes.outline && mesh_.animation.posed && !outline_.reads_posed_edges(mesh_, settings.fins))
        pose_stage_.build_evos(mesh_);
    blend_.apply(mesh_, simplify_amount(settings));
    if (settings.passes.outline) outline_.prepare(mesh_, settings.fins);
    if (settings.passes.shadow) shadow_.prepare(mesh_);
    if (settings.passes.smooth_silhouette) silhouette_.prepare(mesh_);
    if (settings.passes.marks) marks_.prepare(mesh_);
}

void FrameDrawer::pose(const anim::Pose& pose) {
    if (!mesh_.animated()) throw Failure(kExitUsage, "", "the model has no animation: only its rest pose (clip -1) can be drawn");
    pose_stage_.apply(mesh_, pose);
}

void FrameDrawer::rest_pose() {
    if (mesh_.animated()) pose_stage_.rest(mesh_);
}

void FrameDrawer::draw(const InkSettings& settings, const Camera& camera, Viewport viewport, bool clear) {
    const int width = viewport.width, height = viewport.height;
    timer_.start_frame();
    // The target says whether edges can be soft: inkview's --msaa, or the caller's framebuffer.
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    const bool soft_edges = samples > 1;
    glViewport(viewport.x, viewport.y, width, height);
    glDisable(GL_CULL_FACE);  // open meshes show their inside; fins have either winding
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_TRUE);
    if (clear) {
        // Only the viewport: a picture drawn into part of the target leaves the rest alone.
        glEnable(GL_SCISSOR_TEST);
        glScissor(viewport.x, viewport.y, width, height);
        glClearColor(settings.background.r, settings.background.g, settings.background.b, 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }

    // Simplification first: every pass below reads the vertices it rewrites.
    if (settings.simplify.value_or(0.0f) > 0.0f && mesh_.smoothed_levels == 0 && !told_simplify_note_) {
        note("simplify: the file has no SNRM section; the shading stays exact (bake with inkbake --simplify)");
        told_simplify_note_ = true;
    }
    // A posed mesh's normals are the pose's: SNRM smooths the rest pose's, so the blend waits for
    // the rest pose (and the outline's rule with it).
    const bool posed = mesh_.animation.posed;
    const float wanted = posed ? 0.0f : simplify_amount(settings);
    if (posed && simplify_amount(settings) > 0.0f && !told_simplify_note_) {
        note("simplify: off while the model is posed (its smoothed normals are the rest pose's)");
        told_simplify_note_ = true;
    }
    float simplify = 0.0f;
    if (!posed) {
        TimedPass timed(timer_, mesh_.smoothed_levels > 0 ? "simplify" : nullptr);
        simplify = blend_.apply(mesh_, wanted);
    }
    if (wanted > 0.0f && simplify == 0.0f && blend_.too_large(mesh_) && !told_simplify_note_) {
        note("simplify: the mesh's " + std::to_string(mesh_.vertex_count) +
             " vertices pass this GL's storage block size; the shading stays exact");
        told_simplify_note_ = true;
    }

    const PassSelection& passes = settings.passes;
    // What every pass reads alike, uploaded once. The light is given in camera space; the shading
    // functions are evaluated on the model's own (world) normals, so that the ragged noise and
    // the strokes stay fixed to the surface.
    FrameBlock frame;
    frame.view_projection = camera.view_projection;
    frame.eye = camera.eye;
    frame.ortho = camera.ortho ? 1 : 0;
    frame.toward_viewer = camera.toward_viewer;
    frame.alpha = settings.alpha;
    frame.light_world =
        glm::normalize(glm::transpose(camera.world_to_camera_rotation) * glm::normalize(settings.light));
    frame.ragged_amount = settings.ragged_amount;
    frame.camera_right = glm::transpose(camera.world_to_camera_rotation)[0];
    frame.ragged_frequency = 1.0f / (settings.ragged_scale * std::max(mesh_.radius, 1e-30f));
    frame.ink = glm::vec3(0.0f);  // Mignola's ink has no gray
    frame.soft_edges = soft_edges ? 1 : 0;
    frame.viewport = glm::vec2(float(width), float(height));
    frame_uniforms_.upload(frame);

    if (passes.fill || passes.any_line()) {
        FillSettings fill;
        // A line reaches half its width inside the silhouette; one more pixel for rounding.
        // A mark is flat at its center's depth, so the surface under its far half must be
        // pushed back by half a mark (only when there are marks: a file without them renders
        // as if the pass were not asked for).
        const float reach_px = std::max(passes.outline || passes.shadow || passes.smooth_silhouette
                                            ? 0.5f * settings.line_width_px : 0.0f,
                                        passes.marks && mesh_.seed_count > 0 && mesh_.field
                                            ? 0.5f * settings.mark_size_px
                                            : 0.0f);
        fill.depth_offset_px = passes.any_line() ? reach_px + 1.0f : 0.0f;
        fill.two_sided = mesh_.has_boundary;
        // Without the fill, lines still need the surface's depth to hide what it hides.
        {
            TimedPass timed(timer_, passes.fill ? "fill" : "depth");
            fill_.draw(mesh_, fill, /*depth_only=*/!passes.fill);
        }
        if (passes.hatch) {
            TimedPass timed(timer_, "hatch");
            HatchSettings hatch;
            hatch.band = settings.hatch_band;
            hatch.spacing = settings.hatch_spacing * std::max(mesh_.radius, 1e-30f);
            hatch.depth_offset_px = fill.depth_offset_px;
            hatch.two_sided = fill.two_sided;
            hatch_.draw(mesh_, hatch);
        }
    }
    // The chained strokes forget the last frame when the look changed; they read the depth the
    // fill (or the depth pre-pass) left, copied once for the three passes.
    const bool chained = settings.chained_strokes;
    const bool same_look = last_look_ && same_strokes(*last_look_, settings);
    if (!same_look) {
        shadow_.forget_strokes();
        silhouette_.forget_strokes();
        chained_outline_.forget();
    }
    // A still frame: the strokes keep their brush exactly (seams heal only while things move).
    const bool still = same_look && last_look_->time == settings.time && last_view_projection_ == camera.view_projection;
    last_look_ = settings;
    last_view_projection_ = camera.view_projection;
    const GLuint depth = chained && (passes.outline || passes.shadow || passes.smooth_silhouette)
                             ? depth_copy_.copy(viewport.x, viewport.y, width, height)
                             : 0;
    ChainLook chain_look;  // the three passes' (each sets its brush's period)
    chain_look.line_width_px = settings.line_width_px;
    chain_look.min_stroke_px = settings.min_stroke_px;
    chain_look.taper = settings.line_taper;
    chain_look.still = still;
    if (passes.outline) {
        TimedPass timed(timer_, "outline");
        // A posed mesh's fins read EDGE through the posed vertices, but paper fins (or a mesh past
        // the storage block size) need the EVOs built again for this pose.
        if (mesh_.animation.posed && !outline_.reads_posed_edges(mesh_, settings.fins)) pose_stage_.build_evos(mesh_);
        OutlineSettings outline;
        outline.mode = settings.fins;
        outline.line_width_px = settings.line_width_px;
        outline.creases = !settings.creases           ? CreaseRule::none
                          : settings.crease_angle_deg ? CreaseRule::angle
                                                      : CreaseRule::baked;
        outline.crease_angle_deg = settings.crease_angle_deg.value_or(0.0f);
        outline.simplify = simplify;
        if (outline_.simplification_applies(mesh_, simplify)) {
            coverage_.draw(mesh_, width, height);
            outline.coverage = coverage_.texture();
        }
        if (chained) {
            ChainLook look = chain_look;
            look.stroke_period_px = chained_outline_.stroke_period(settings.line_width_px);
            chained_outline_.draw(mesh_, frame, outline, look, depth, viewport.x, viewport.y);
        } else {
            outline_.draw(mesh_, frame, outline);
        }
    }
    ContourSettings contour;
    contour.line_width_px = settings.line_width_px;
    contour.taper = settings.line_taper;
    contour.chained = settings.chained_strokes;
    contour.viewport_x = viewport.x;
    contour.viewport_y = viewport.y;
    contour.depth = depth;
    contour.chain = chain_look;
    if (passes.shadow) {
        TimedPass timed(timer_, "shadow");
        shadow_.draw(mesh_, frame, contour);
    }
    if (passes.smooth_silhouette) {
        TimedPass timed(timer_, "smooth-silhouette");
        silhouette_.draw(mesh_, frame, contour);
    }
    if (passes.marks) {
        TimedPass timed(timer_, "marks");
        MarkSettings marks;
        marks.band = settings.mark_band;
        marks.curvature = settings.mark_curvature;
        marks.size_px = settings.mark_size_px;
        marks_.draw(mesh_, marks);
    }
    last_passes_ = passes;
}

uint32_t FrameDrawer::stroke_segment_count() const {
    return (last_passes_.shadow ? shadow_.segment_count() : 0) +
           (last_passes_.smooth_silhouette ? silhouette_.segment_count() : 0);
}

}  // namespace inkfin
