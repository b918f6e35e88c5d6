// The library's face (inkfin/render.h) over the runtime's parts: a Model is a LoadedMesh, a
// Renderer is a FrameDrawer over the uploaded mesh and the target's size.
#include "inkfin/render.h"

#include <chrono>

#include "camera.h"
#include "gpu_mesh.h"
#include "render_internals.h"

namespace inkfin {

namespace {

ModelInfo info_of(const GpuMesh& mesh) {
    ModelInfo info;
    info.vertices = mesh.vertex_count;
    info.triangles = mesh.triangle_count;
    info.edges = mesh.edge_count;
    info.center = mesh.center;
    info.radius = mesh.radius;
    info.has_field = bool(mesh.field);
    info.has_marks = mesh.seed_count > 0;
    return info;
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
    model.info_.triangles = uint32_t(view.triangles.size);
    model.info_.edges = uint32_t(view.edges.size);
    model.info_.center = model.mesh_->bbox_center;
    model.info_.radius = model.mesh_->radius;
    model.info_.has_field = !view.field.empty();
    model.info_.has_marks = !view.seeds.empty();
    return model;
}

LoadedMesh& RenderInternals::mesh(Model& model) { return *model.mesh_; }

// ---- Renderer

struct Renderer::State {
    FrameDrawer drawer;
    int width = 1;
    int height = 1;
    UploadTimings timings;
};

Renderer::Renderer(Model& model) {
    if (!model.mesh_ || !model.mesh_->file.data())
        throw Failure(kExitUsage, model.path_, "this Model was already uploaded by another Renderer; open the file again");
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point start) {
        return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    };
    auto step = Clock::now();
    state_ = std::make_unique<State>();  // the fill program and the stroke texture
    state_->timings.programs_ms = since(step);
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

void Renderer::resize(int width, int height) {
    if (width < 1 || height < 1)
        throw Failure(kExitUsage, "", "a renderer's size must be at least 1 x 1, got " + std::to_string(width) +
                                          " x " + std::to_string(height));
    state_->width = width;
    state_->height = height;
}

void Renderer::prepare(const InkSettings& settings) { state_->drawer.prepare(settings); }

void Renderer::draw(const InkSettings& settings, const CameraMatrices& camera) {
    state_->drawer.draw(settings, camera_from_matrices(camera.view, camera.projection), state_->width,
                        state_->height);
}

ModelInfo Renderer::info() const { return info_of(state_->drawer.mesh()); }

FrameDrawer& RenderInternals::drawer(Renderer& renderer) { return renderer.state_->drawer; }
const UploadTimings& RenderInternals::timings(const Renderer& renderer) { return renderer.state_->timings; }

}  // namespace inkfin
