// importers.h — one function per input format, and the dispatcher that picks one.
//
// Each importer appends to `out` and returns an ImportError on failure. Bad data is an error
// value, never a crash, an abort or an unbounded allocation: counts read from a file are checked
// against the bytes that are actually there before anything is reserved.
#pragma once

#include <string>
#include <string_view>

#include "polygon_soup.h"

namespace inkbake {

ImportError import_obj(const std::string& path, PolygonSoup& out);
ImportError import_ply(const std::string& path, PolygonSoup& out);   // ascii, binary LE and BE
ImportError import_off(const std::string& path, PolygonSoup& out);
ImportError import_stl(const std::string& path, PolygonSoup& out);   // ascii and binary
ImportError import_gltf(const std::string& path, PolygonSoup& out);  // .gltf and .glb, Draco

// The OBJ parser on text already decoded (see decode_text), cut into `chunks` pieces that are
// parsed at the same time; import_obj picks the count from the file's size and the cores. The
// result never depends on the count (the tests hold it to that).
ImportError parse_obj_text(std::string_view text, PolygonSoup& out, size_t chunks);

// Picks the importer by the file's content; the extension only breaks a tie, when the content
// carries no format's signature (format_sniff.h has the rule). A pipe or device is taken for
// what its name says. An empty file, and a file of no format, are refused naming what was
// looked for.
ImportError import_any(const std::string& path, PolygonSoup& out);

}  // namespace inkbake
