// fuzz_emesh_rehashed — the validator's structural checks on arbitrary bytes. Raw mutations of a
// file almost always break a section hash or the table hash first, and a file whose hashes fail
// tells nothing about the vertex, edge, field and seed checks behind them. So this target
// recomputes every section hash and the table hash of the mutated bytes (where the header and
// the table say where they are, and those ranges lie inside the input) before it reads them:
// each mutation then reaches the checks of the payloads. Seed it with valid small files.
//
// Besides ASan and UBSan, it checks two promises: a file validate() accepts opens with open(),
// and its META (if any) reads as one JSON object through the format library's strict reader.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "emesh.h"
#include "json_text.h"

namespace {

template <class T>
T load(const uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// Recomputes the hashes in place, touching only what lies inside the bytes.
void rehash(uint8_t* bytes, size_t size) {
    if (size < sizeof(emesh::Header)) return;
    const emesh::Header h = load<emesh::Header>(bytes);
    if (h.header_size < sizeof(emesh::Header) || h.header_size > size) return;
    if (h.entry_size < sizeof(emesh::SectionEntry) || h.table_offset > size) return;
    if (h.section_count > (size - h.table_offset) / h.entry_size) return;
    for (uint32_t i = 0; i < h.section_count; ++i) {
        uint8_t* at = bytes + h.table_offset + uint64_t(i) * h.entry_size;
        emesh::SectionEntry e = load<emesh::SectionEntry>(at);
        if (e.offset > size || e.size > size - e.offset) continue;
        e.hash = emesh::xxh64(bytes + e.offset, size_t(e.size));
        std::memcpy(at + offsetof(emesh::SectionEntry, hash), &e.hash, sizeof e.hash);
    }
    // The table may overlap the header's table_hash field; the hash then depends on itself and
    // cannot be made right, which validate() must report like any other mismatch.
    const uint64_t table_hash = emesh::header_table_hash(bytes);
    std::memcpy(bytes + offsetof(emesh::Header, table_hash), &table_hash, sizeof table_hash);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // A mapping is page-aligned; give the reader the 8-byte alignment it asks for.
    std::vector<uint64_t> aligned((size + 7) / 8 + 1);
    if (size) std::memcpy(aligned.data(), data, size);
    uint8_t* bytes = reinterpret_cast<uint8_t*>(aligned.data());
    rehash(bytes, size);
    const std::vector<emesh::Error> problems = emesh::validate(bytes, size);
    emesh::View view;
    const emesh::Error opened = emesh::open(bytes, size, view);
    if (problems.empty()) {
        if (opened) abort();  // validate() accepted what the load path refuses
        if (view.metadata.data) {
            emesh::JsonValue meta;
            std::string error;
            if (!emesh::parse_json(view.metadata.data, view.metadata.size, meta, error) ||
                meta.type != emesh::JsonValue::Type::object)
                abort();
        }
    }
    return 0;
}
