// What inkview reaches beneath the library's face (inkfin/render.h) for its diagnostics: the
// frame drawer (--dump-segments, --bench) and the upload's timings (--profile).
// Not installed: a program embedding the renderer has no use for these.
#pragma once

#include "anim/pose.h"
#include "frame_drawer.h"
#include "inkfin/render.h"
#include "loaded_mesh.h"

namespace inkfin {

// What making a Renderer cost, for --profile (CPU time on the calling thread; no glFinish).
struct UploadTimings {
    double programs_ms = 0.0;   // the fill program and the stroke texture
    double upload_ms = 0.0;     // the sections into GL buffers, the hash check's answer included
    double hash_wait_ms = 0.0;  // of upload_ms, the wait for the hash threads
};

struct RenderInternals {
    static FrameDrawer& drawer(Renderer& renderer);
    static const UploadTimings& timings(const Renderer& renderer);
    static const anim::Rig& rig(const Renderer& renderer);  // the model's animation (empty: a still file)
};

}  // namespace inkfin
