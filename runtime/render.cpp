// The library's face (inkfin/render.h) over the runtime's parts: a Model is a LoadedMesh, a
// Renderer is a FrameDrawer over the uploaded mesh and the target's size.
#include "inkfin/render.h"

#include <chrono>
#include <cmath>
#include <string>

#include <epoxy/gl.h>

#include "camera.h"
#include "gl_check.h"
#include "anim/pose.h"
#include "gpu_mesh.h"
#include "render_internals.h"

namespace inkfin {

namespace {

// The depth bits of the bound draw framebuffer (the default one's, or an FBO's attachment).
bool target_has_depth() {
    GLint framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    GLint type = GL_NONE;
    glGetNamedFramebufferAttachmentParameteriv(GLuint(framebuffer), framebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT,
                                               GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_NONE) return false;
    GLint bits = 0;
    glGetNamedFramebufferAttachmentParameteriv(GLuint(framebuffer), framebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT,
                                               GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
    return bits > 0;
}

// What would make a picture silently wrong, refused with the field's name. The style limits of
// inkview's options (alpha from -1 to 1, widths up to 256 px, ...) are the command line's.
void check_ink_settings(const InkSettings& s) {
    auto refuse = [](const char* field, const std::string& why) {
        throw Failure(kExitUsage, "", std::string("InkSettings::") + field + " " + why);
    };
    auto finite = [&](const char* field, float value) {
        if (!std::isfinite(value)) refuse(field, "is not a finite number");
    };
    auto positive = [&](const char* field, float value) {
        finite(field, value);
        if (!(value > 0.0f)) refuse(field, "must be above 0, got " + std::to_string(value));
    };
    for (int i = 0; i < 3; ++i) finite("light", s.light[i]);
    if (s.light == glm::vec3(0.0f)) refuse("light", "must not be 0, 0, 0 (it is a direction)");
    for (int i = 0; i < 3; ++i) finite("background", s.background[i]);
    finite("alpha", s.alpha);
    positive("line_width_px", s.line_width_px);
    finite("ragged_amount", s.ragged_amount);
    positive("ragged_scale", s.ragged_scale);
    finite("line_taper", s.line_taper);
    positive("mark_size_px", s.mark_size_px);
    finite("mark_band", s.mark_band);
    finite("mark_curvature", s.mark_curvature);
    finite("hatch_band", s.hatch_band);
    positive("hatch_spacing", s.hatch_spacing);
    if (s.crease_angle_deg) finite("crease_angle_deg", *s.crease_angle_deg);
    if (s.simplify && !(*s.simplify >= 0.0f && *s.simplify <= 1.0f))
        refuse("simplify", "must be from 0 to 1, got " + std::to_string(*s.simplify));
    if (!std::isfinite(s.time)) refuse("time", "is not a finite number");
}

// The clip must be one the model has (or -1, the rest pose).
void check_clip(const InkSettings& s, const ModelInfo& info) {
    if (s.clip < -1 || s.clip >= int(info.clips.size()))
        throw Failure(kExitUsage, "", "InkSettings::clip " + std::to_string(s.clip) + " is not a clip of this model (" +
                                          (info.clips.empty() ? std::string("it has none: -1 draws its only pose")
                                                              : "0 to " + std::to_string(info.clips.size() - 1)) +
                                          ")");
}


}  // namespace

// ---- Model

Model::Model() : mesh_(std::make_unique<LoadedMesh>()) {}
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

Model Model::open(const std::string& path, bool check_hashes) {
    Model model;
    *model.mesh_ = load_mesh(path, check_hashes);
    const emesh::View& view = model.mesh_->view;
    model.path_ = path;
    model.info_.vertices = uint32_t(view.vertices.size);
    model.info_.render_vertices = uint32_t(view.render_vertices.empty() ? view.vertices.size : view.render_vertices.size);
    model.info_.simplify_levels = uint32_t(view.smoothed_levels());
    model.info_.triangles = uint32_t(view.triangles.size);
    model.info_.edges = uint32_t(view.edges.size);
    model.info_.center = model.mesh_->bbox_center;
    model.info_.half_extent = model.mesh_->bbox_half;
    model.info_.radius = model.mesh_->radius;
    model.info_.has_field = !view.field.empty();
    model.info_.has_marks = !view.seeds.empty();
    const anim::Rig& rig = model.mesh_->rig;
    model.info_.joints = uint32_t(view.joints.size);
    model.info_.morph_targets = uint32_t(view.morph_targets.size);
    for (size_t c = 0; c < rig.clips.size(); ++c) model.info_.clips.push_back({rig.clip_names[c], double(rig.clips[c].duration)});
    return model;
}

void Model::verify() {
    if (!mesh_) throw Failure(kExitUsage, "", "this Model was moved from; use the one it was moved to");
    finish_hash_check(*mesh_);
}

// ---- Renderer

struct Renderer::State {
    FrameDrawer drawer;
    int x = 0, y = 0, width = 1, height = 1;  // the viewport
    UploadTimings timings;
    ModelInfo info;  // the Model's, from its header and section sizes
    anim::Rig rig;   // the Model's animation (empty for a still file)
};

Renderer::Renderer(Model& model) {
    if (!model.mesh_) throw Failure(kExitUsage, "", "this Model was moved from; use the one it was moved to");
    if (!model.mesh_->file.data())
        throw Failure(kExitUsage, model.path_, "this Model was already uploaded by another Renderer; open the file again");
    require_gl_45();
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point start) {
        return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    };
    auto step = Clock::now();
    state_ = std::make_unique<State>();  // the fill program and the stroke texture
    state_->timings.programs_ms = since(step);
    state_->info = model.info_;
    state_->rig = model.mesh_->rig;
    step = Clock::now();
    LoadedMesh& mesh = *model.mesh_;
    state_->drawer.set_mesh(upload_mesh(mesh));
    state_->timings.upload_ms = since(step);
    state_->timings.hash_wait_ms = mesh.hash_wait_ms;
    mesh = LoadedMesh();  // the GPU has the bytes: unmapped, so nothing done to the file can fault us
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

void Renderer::resize(int width, int height) { set_viewport(0, 0, width, height); }

void Renderer::set_viewport(int x, int y, int width, int height) {
    State& state = checked_state();
    if (width < 1 || height < 1)
        throw Failure(kExitUsage, "", "a renderer's size must be at least 1 x 1, got " + std::to_string(width) +
                                          " x " + std::to_string(height));
    state.x = x;
    state.y = y;
    state.width = width;
    state.height = height;
}

void Renderer::prepare(const InkSettings& settings) {
    check_ink_settings(settings);
    checked_state().drawer.prepare(settings);
}

void Renderer::draw(const InkSettings& settings, const CameraMatrices& camera, Clear clear) {
    State& state = checked_state();
    check_ink_settings(settings);
    check_clip(settings, state.info);
    // The pose first: every pass reads the vertices it writes. The CPU's share is a matrix per
    // joint and a weight per target; the rest pose is the file's own buffers.
    if (settings.clip >= 0) state.drawer.pose(anim::evaluate(state.rig, settings.clip, settings.time));
    else state.drawer.rest_pose();
    if (!target_has_depth())
        throw Failure(kExitUsage, "", "the bound framebuffer has no depth buffer; the renderer needs one (the surface "
                                      "hides the lines behind it)");
    state.drawer.draw(settings, camera_from_matrices(camera.view, camera.projection),
                      {state.x, state.y, state.width, state.height}, clear == Clear::target);
}

ModelInfo Renderer::info() const { return checked_state().info; }

Renderer::State& Renderer::checked_state() const {
    if (!state_) throw Failure(kExitUsage, "", "this Renderer was moved from; use the one it was moved to");
    return *state_;
}

FrameDrawer& RenderInternals::drawer(Renderer& renderer) { return renderer.state_->drawer; }
const UploadTimings& RenderInternals::timings(const Renderer& renderer) { return renderer.state_->timings; }
const anim::Rig& RenderInternals::rig(const Renderer& renderer) { return renderer.state_->rig; }

}  // namespace inkfin
