// The outline's brush texture (samples/ink_stroke.png, embedded at build time): red channel =
// ink density, along the stroke in s (repeats), across it in t.
#pragma once

#include "gl_objects.h"

namespace inkfin {

struct StrokeTexture {
    GlTexture texture;
    float aspect = 1.0f;  // width / height: one repeat covers aspect * line width pixels
};

// Throws InternalError when the embedded PNG does not decode (a build problem).
StrokeTexture load_stroke_texture();

}  // namespace inkfin
