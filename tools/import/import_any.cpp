// import_any.cpp — picks an importer by the file's content, its name breaking a tie
// (format_sniff.h has the rule).
#include <sys/stat.h>

#include "file_bytes.h"
#include "format_sniff.h"
#include "importers.h"

namespace inkbake {
namespace {

using Importer = ImportError (*)(const std::string&, PolygonSoup&);

Importer importer_of(InputFormat format) {
    switch (format) {
    case InputFormat::obj: return import_obj;
    case InputFormat::ply: return import_ply;
    case InputFormat::off: return import_off;
    case InputFormat::stl: return import_stl;
    case InputFormat::gltf_json:
    case InputFormat::glb: return import_gltf;  // it tells the two containers apart itself
    case InputFormat::unknown: break;
    }
    return nullptr;
}

bool is_stream(const std::string& path) {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode);
}

}  // namespace

ImportError import_any(const std::string& path, PolygonSoup& out) {
    const InputFormat named = format_from_extension(path);
    // A pipe or a device can be read only once: sniffing would eat the bytes the importer
    // needs, so a stream is taken for what its name says.
    if (named != InputFormat::unknown && is_stream(path)) return importer_of(named)(path, out);

    std::string head;
    uint64_t file_size = 0;
    if (ImportError error = read_file_head(path, kSniffBytes, head, file_size)) return error;
    if (head.empty()) return invalid_input("the file is empty");
    if (is_stream(path)) {
        return invalid_input("a stream's format is taken from its name, and this name has no "
                             ".obj .ply .off .stl .gltf or .glb extension");
    }
    const InputFormat found = format_from_content(head, file_size);
    if (found != InputFormat::unknown) return importer_of(found)(path, out);
    if (named == InputFormat::unknown) return invalid_input(unrecognised_format_message());
    std::string why;
    if (!content_could_be(named, head, why)) return invalid_input(why);
    return importer_of(named)(path, out);
}

}  // namespace inkbake
