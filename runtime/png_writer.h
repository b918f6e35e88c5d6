// PNG output that never leaves a partial file: encode in memory, then emesh::write_atomically
// (a temporary beside the destination, fsync, rename over it), or all of it to standard output
// for "-". The name is checked first, before any GL (emesh::check_output, output_path.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image.h"

namespace inkfin {

// What inkview writes: {".png"} (any letter case).
const std::vector<std::string>& image_extensions();

// Throws Failure(kExitUsage or kExitIo, path, reason) for an output inkview must not write: an
// input, a device, FIFO, socket or folder, a read-only file, another extension.
void check_image_output(const std::string& path, const std::vector<std::string>& inputs);

// "-" writes to standard output. Throws Failure(kExitIo, path, reason); on failure `path` is
// untouched and no temporary stays.
void write_png_atomic(const std::string& path, const Image& image);

// The PNG bytes of `image` (Failure naming `subject` when they cannot be made): what
// write_png_atomic writes, and what a frame sequence writes beside its destinations.
std::vector<uint8_t> encode_png(const Image& image, const std::string& subject);

}  // namespace inkfin
