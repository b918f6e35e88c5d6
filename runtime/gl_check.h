// Checks on the current GL context that turn GL trouble into InternalError.
#pragma once

namespace inkfin {

// Throws unless the current context is OpenGL 4.5 or newer (core).
void require_gl_45();
// Throws naming `what` when glGetError reports an error (drains all pending errors).
void check_gl(const char* what);
// One line for --profile: the GL_RENDERER and GL_VERSION strings.
const char* gl_renderer_name();
const char* gl_version_name();

}  // namespace inkfin
