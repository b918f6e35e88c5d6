// format_sniff.h — which input format a file is, told from its first bytes and its size.
//
// The rule (README.md, "Bake"): a file whose content carries a format's signature is read as
// that format, whatever its name says; the extension only decides when the content carries no
// signature, and then only if the content could still be of that format (the format's own
// importer then says what is wrong). Anything else is refused, naming what was looked for.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace inkbake {

enum class InputFormat { unknown, obj, ply, off, stl, gltf_json, glb };

// The bytes a sniffer looks at: enough for every signature below, a comment block included.
constexpr size_t kSniffBytes = 4096;

// By the name's last extension, case-insensitive: .obj .ply .off .stl .gltf .glb.
InputFormat format_from_extension(const std::string& path);

// The format whose signature `head` (the file's first kSniffBytes bytes) carries, or unknown.
// Signatures, in the order they are tried:
//   GLB          the magic "glTF" at byte 0
//   binary STL   the size is exactly 84 + 50 x the little-endian count at bytes 80..83 (also
//                when the 80-byte header starts with "solid", as many exporters write)
//   PLY          "ply" and a line break at byte 0
//   glTF JSON    text whose first byte after a BOM and whitespace is '{'
//   ASCII STL    text whose first word is "solid", with "facet" or "endsolid" after it
//   OFF          text whose first word (after blank and '#' lines) is [ST][C][N][4][n]OFF
//   OBJ          text whose first word (after blank and '#' lines) is an OBJ statement
//                (v, vt, vn, vp, f, l, p, o, g, s, mg, usemtl, mtllib, cstype, deg)
// "Text": no NUL and no control byte but tab, line breaks, form feed, vertical tab and the DOS
// end-of-file mark 0x1A (UTF-8 and UTF-16 with a BOM count as text).
InputFormat format_from_content(std::string_view head, uint64_t file_size);

// Without a signature, whether the content could still be `format` (for OBJ, OFF and glTF JSON
// it has no NUL byte, which their readers refuse; it starts with "ply" for PLY; it is not text
// or starts with "solid" for STL; a GLB needs its magic). When it cannot, `why` says what the format would need, e.g. `not a GLB: bad magic
// "v 0 " (a GLB starts with "glTF")`.
bool content_could_be(InputFormat format, std::string_view head, std::string& why);

// The message for a file with no signature and no extension to go by.
std::string unrecognised_format_message();

}  // namespace inkbake
