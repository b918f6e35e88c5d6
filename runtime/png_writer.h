// PNG output that never leaves a partial file: encode in memory, then emesh::write_atomically
// (a temporary beside the destination, fsync, rename over it).
#pragma once

#include <string>

#include "image.h"

namespace inkfin {

// Throws Failure(kExitIo, path, reason); on failure `path` is untouched and no temporary stays.
void write_png_atomic(const std::string& path, const Image& image);

}  // namespace inkfin
