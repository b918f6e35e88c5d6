// Checks on the current GL context that turn GL trouble into InternalError.
#pragma once

#include <cstddef>

namespace inkfin {

// Throws unless the current context is OpenGL 4.5 or newer (core).
void require_gl_45();
// Throws naming `what` when glGetError reports an error (drains all pending errors).
void check_gl(const char* what);
// glNamedBufferStorage, then a check: a buffer above 2 GiB, or one the driver cannot make
// (GL_OUT_OF_MEMORY), throws InternalError naming `what` and the size before anything can use it
// (llvmpipe crashed drawing 2.7 GB of paper fins).
// Work groups of `group_size` invocations that cover `count` items, at most `max_groups` (65535:
// the least GL_MAX_COMPUTE_WORK_GROUP_COUNT any GL allows on x); the compute shaders stride past it.
unsigned compute_groups(size_t count, unsigned group_size, unsigned max_groups = 65535);

void buffer_storage_checked(unsigned buffer, size_t bytes, const void* data, unsigned flags, const char* what);
// One line for --profile: the GL_RENDERER and GL_VERSION strings.
const char* gl_renderer_name();
const char* gl_version_name();

}  // namespace inkfin
