// Links GL programs from the shaders embedded at build time (shaders/, includes resolved).
#pragma once

#include <epoxy/gl.h>

#include <vector>

#include "gl_objects.h"

namespace inkfin {

struct ShaderStage {
    GLenum type;       // GL_VERTEX_SHADER, ...
    const char* name;  // embedded file name, e.g. "fill.vert"
};

// Compiles and links; throws InternalError with the driver's log on failure.
GlProgram build_program(const std::vector<ShaderStage>& stages);

}  // namespace inkfin
