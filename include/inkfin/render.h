// inkfin/render.h: the ink renderer as a library. Open a baked .emesh file, make a renderer on
// your own OpenGL 4.5 core context, and draw the model as an ink drawing into whatever
// framebuffer is bound, from your camera:
//
//     inkfin::Model model = inkfin::Model::open("ogre.emesh");   // no GL needed yet
//     inkfin::Renderer renderer(model);                          // uploads; context current
//     renderer.resize(width, height);
//     inkfin::InkSettings look;                                  // the defaults of inkview
//     look.passes.shadow = true;
//     renderer.draw(look, inkfin::orbit_camera(renderer.info(), 30.0f, 10.0f, width, height));
//
// Everything here throws inkfin::Failure (inkfin/failure.h) with what went wrong and the file it
// is about. The renderer keeps GL objects of the context that was current when it was made:
// make, draw with, and destroy it with that context current. One context, one thread.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "inkfin/failure.h"

namespace inkfin {

// How the outline's fins become screen quads (runtime/README.md compares them): the paper's
// expanded vertex layout, one instanced quad per edge pulled from the edge buffer, or a geometry
// shader. They draw the same picture.
enum class FinMode { paper, pulled, geometry };
inline const char* fin_mode_name(FinMode mode) {
    switch (mode) {
    case FinMode::paper: return "paper";
    case FinMode::pulled: return "pulled";
    case FinMode::geometry: return "geometry";
    }
    return "?";
}
// The fastest mode on the current context's GL (what inkview uses unless told): the geometry
// shader on Mesa's software renderers, pulled fins on GPUs. Needs a current context.
FinMode default_fin_mode();

// The passes, drawn in this order over the fill. Marks and hatch draw nothing on a file baked
// without --marks / --field.
struct PassSelection {
    bool fill = true;
    bool outline = true;
    bool shadow = false;             // the stroke on the boundary of the black region
    bool smooth_silhouette = false;  // the zero set of interpolated n.v
    bool marks = false;              // small ink marks at the baked seeds (needs SEED and FELD)
    bool hatch = false;              // strokes along the baked field in the shadow (needs FELD)
    // Passes drawn over the surface that need its depth (the fill, or a depth-only pre-pass).
    bool any_line() const { return outline || shadow || smooth_silhouette || marks || hatch; }
};

// The look: everything the picture depends on except the camera and the target's size. The
// defaults are inkview's (but for `fins`: inkview picks default_fin_mode()).
struct InkSettings {
    glm::vec3 light{-1.0f, 1.0f, 1.0f};  // toward the light, camera space; normalized when used
    float alpha = 0.35f;                 // n.l below alpha is black
    PassSelection passes;
    float line_width_px = 4.0f;
    glm::vec3 background{1.0f, 1.0f, 1.0f};
    FinMode fins = FinMode::pulled;
    // Creases: by default the edges the bake flagged (hard edges and long sharp folds: inkbake's
    // --crease-angle and --crease-min-run; files of format 1.2 or later, where CREASE is that
    // decision), where one of their faces is lit (a crease between two
    // black faces adds nothing to the black). crease_angle_deg set: instead every edge whose
    // faces differ by more than that angle, lit or not (the paper's rule). creases false: none.
    bool creases = true;
    std::optional<float> crease_angle_deg;
    // Noise of the object-space position added to n.l - alpha (fill and shadow stroke alike);
    // ragged_scale is the noise's feature size in model radii. 0: the clean curve.
    float ragged_amount = 0.0f;
    float ragged_scale = 0.15f;
    float line_taper = 0.0f;  // 0..1: how much the strokes' width follows a brush (points, pressure)
    // Strokes, not segments: the shadow and silhouette lines linked into chains on the GPU and
    // each drawn as one brush stroke (arc-length texture carried from frame to frame, mitred
    // joins, visibility on the centre line). false: each segment on its own, the paper's look.
    bool chained_strokes = true;
    // Chained strokes shorter than this on the screen are left out (the speckle of short
    // pieces on scans). Pixels.
    float min_stroke_px = 12.0f;
    // The marks pass: a mark's size on screen, and where marks appear: in the lit band
    // 0 < n.l - alpha < mark_band (near the terminator), or where |k1| times the model's radius
    // is above mark_curvature (curved regions; a sphere is 1).
    float mark_size_px = 10.0f;
    float mark_band = 0.3f;
    float mark_curvature = 4.0f;
    // The hatch pass: stripes in the shadow and in the gray band 0 <= n.l - alpha < hatch_band,
    // hatch_spacing model radii apart on the surface.
    float hatch_band = 0.15f;
    float hatch_spacing = 0.025f;
    // Shape simplification, 0..1, for files baked with inkbake --simplify (ModelInfo::
    // simplify_levels > 0): the shading normal blended toward the surface's normals smoothed at
    // the baked scales (1: the coarsest), for every pass alike, and silhouettes of bumps on a
    // surface whose smoothed normal faces the viewer left out. 0: the paper's exact shading.
    // Unset: kDefaultSimplify for such files, 0 for others (which have nothing to blend toward).
    std::optional<float> simplify;
    // Animated files (format 1.4, ModelInfo::clips): the clip drawn, an index into
    // ModelInfo::clips, or -1 for the rest pose (a still file's only pose); and the time in it,
    // seconds. A clip holds its first and last keys outside them: to loop, pass the time modulo
    // its duration. The framing (orbit_camera) stays the rest pose's, so a walk does not zoom.
    int clip = -1;
    double time = 0.0;
};

constexpr float kDefaultSimplify = 0.5f;

// The caller's camera: world to camera, and camera to clip space (OpenGL conventions, as
// glm::lookAt and glm::perspective or glm::ortho make them). The model is drawn in the file's own
// coordinates (its model matrix is the identity).
struct CameraMatrices {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
};

// What a baked file holds, for framing and for a status line.
struct ModelInfo {
    uint32_t vertices = 0;         // welded by position, as `emesh info` counts them
    uint32_t render_vertices = 0;  // drawn: more than `vertices` where hard edges split the normals
    uint32_t triangles = 0;
    uint32_t edges = 0;
    glm::vec3 center{0.0f};  // the bounding box's center
    glm::vec3 half_extent{0.0f};  // half the bounding box's size on each axis
    float radius = 1.0f;     // the largest distance of a vertex from center (never 0)
    bool has_field = false;  // FELD: hatch and marks can draw
    bool has_marks = false;  // SEED: marks can draw
    uint32_t simplify_levels = 0;  // SNRM's smoothing scales: InkSettings::simplify has them to blend toward
    // Animation (format 1.4): the skin's joints, the morph targets, and the clips (empty for a
    // still file).
    uint32_t joints = 0;
    uint32_t morph_targets = 0;
    struct Clip {
        std::string name;
        double duration = 0.0;  // seconds
    };
    std::vector<Clip> clips;
};

// How a camera frames the model: Framing::sphere, its bounding sphere spans `fit` of half the
// shorter side (the same size from every direction: turntables keep their scale);
// Framing::box, its bounding box as seen from the camera fills `fit` of the picture on the side
// it binds (a wide model fills the width of a wide picture).
enum class Framing { sphere, box };

// inkview's camera: looking at the model's center from azimuth (about +Y, from +Z toward +X) and
// elevation (toward +Y), framed in a width x height picture (docs/conventions.md).
CameraMatrices orbit_camera(const ModelInfo& model, float azimuth_deg, float elevation_deg, int width,
                            int height, bool ortho = false, float fit = 0.9f, Framing framing = Framing::sphere);

// What the renderer says, once, when asked for something it cannot give: the hatch pass on a
// file without a field, more stroke segments than this GL can store. Not errors: the picture is
// drawn without them. By default each note is a line on stderr, `inkfin: NOTE`; a program can
// take them instead (an empty handler puts the default back).
using NoteHandler = std::function<void(const std::string& note)>;
void set_note_handler(NoteHandler handler);

struct LoadedMesh;        // the runtime's own types, not part of the library's interface
struct RenderInternals;   // what inkview's diagnostics reach (runtime/render_internals.h)

// A baked file, mapped and checked: its structure and every index at open (a malformed file
// never meets GL), its hashes on other threads from then until a Renderer is made from it.
class Model {
public:
    // Throws Failure: kExitIo when the file cannot be read, kExitInvalidFile when it is not a
    // valid .emesh (the message names the rule). check_hashes false: draw a file whose hashes do
    // not match (still structurally safe, only maybe not what was baked).
    static Model open(const std::string& path, bool check_hashes = true);
    ~Model();
    Model(Model&&) noexcept;
    Model& operator=(Model&&) noexcept;

    const std::string& path() const { return path_; }
    ModelInfo info() const { return info_; }
    // Waits for the hash check open() started and throws HashMismatch when a hash differs: a
    // damaged file found before there is a window or a context. Optional (a Renderer waits for
    // the check itself), and at once when open() was told not to check.
    void verify();

private:
    Model();
    friend class Renderer;
    friend struct RenderInternals;
    std::string path_;
    ModelInfo info_;
    std::unique_ptr<LoadedMesh> mesh_;  // the mapping: handed to the GPU (and dropped) by a Renderer
};

class Renderer {
public:
    // Copies the model into GL buffers on the current context (an OpenGL 4.5 core context) and
    // compiles the fill program. Throws Failure: HashMismatch (kExitInvalidFile) when a hash
    // differs, kExitIo when the file changed while it was read, kExitInternal for GL (older than
    // 4.5, out of memory). Without a current context libepoxy aborts the program: make one first.
    // The file's bytes go to the GPU and its mapping is dropped: a Model makes one Renderer (its
    // path and info stay). Making a second from it throws Failure kExitUsage.
    explicit Renderer(Model& model);
    ~Renderer();  // frees the GL objects: the context must be current
    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;

    // The target's size in pixels: line widths and marks are in pixels. The picture covers
    // (0, 0, width, height); set_viewport() draws into a part of the target instead. Until
    // either is called, 1 x 1.
    void resize(int width, int height);
    void set_viewport(int x, int y, int width, int height);
    // Compiles and builds what drawing `settings` needs, so the next draw is only drawing
    // (optional: draw() does it when needed).
    void prepare(const InkSettings& settings);
    // Draws the selected passes into the bound framebuffer, over the viewport. The target needs a
    // depth buffer (the surface hides the lines behind it): without one, Failure kExitUsage.
    // Clear::target first clears the viewport to the background (color and depth);
    // Clear::nothing draws over what is there, depth-tested against it, so a model joins a scene
    // already drawn (or a second model the first). A multisampled target (GL_SAMPLES >= 2) gets
    // soft edges. Settings that cannot draw (a value not finite, a zero light, a width or scale
    // not above 0) throw Failure kExitUsage naming the field.
    //
    // GL state afterwards: the viewport, depth test on with GL_LEQUAL, depth writes on, blending
    // and face culling off, the scissor test off; the program, vertex array, buffers and the
    // textures on units 0 to 3 bound are the renderer's; the draw framebuffer is the one bound
    // before (simplification draws a mask into its own and binds yours again). Set what your own
    // drawing needs after it.
    enum class Clear { target, nothing };
    void draw(const InkSettings& settings, const CameraMatrices& camera, Clear clear = Clear::target);
    ModelInfo info() const;

private:
    friend struct RenderInternals;
    struct State;
    State& checked_state() const;  // throws Failure kExitUsage on a moved-from Renderer
    std::unique_ptr<State> state_;
};

}  // namespace inkfin
