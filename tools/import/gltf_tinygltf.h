// gltf_tinygltf.h — the one place the glTF importer includes tinygltf.
//
// Debian's libtinygltf is a shared library, built with the header's defaults: nlohmann/json,
// stb_image and stb_image_write, file system callbacks, no Draco. What we compile here must
// describe that build, so no TINYGLTF_* configuration macro is defined before the include (the
// inline TinyGLTF constructor, for one, points at the default image loader and file system
// functions that only exist when TINYGLTF_NO_STB_IMAGE and TINYGLTF_NO_FS are not defined), and
// never TINYGLTF_IMPLEMENTATION: the implementation lives in the .so.
//
// Without its implementation part the header needs only the standard library, and it compiles
// warning-free under -Wall -Wextra (checked with GCC 12 outside /usr/include too).
#pragma once

#include <tiny_gltf.h>
