// fuzz_emesh — the .emesh reader and validator on arbitrary bytes. Both must return errors for
// anything malformed and never read outside the buffer (ASan) or hit undefined behaviour (UBSan).
// Also checks the reader's promise: when open() accepts a file, every index it exposes is in range
// (render triangles and the render map included).
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "emesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // A mapping is page-aligned; give the reader the 8-byte alignment it asks for.
    std::vector<uint64_t> aligned((size + 7) / 8 + 1);
    if (size) std::memcpy(aligned.data(), data, size);
    const uint8_t* bytes = reinterpret_cast<const uint8_t*>(aligned.data());
    emesh::View view;
    if (!emesh::open(bytes, size, view)) {
        for (const emesh::Triangle& t : view.triangles)
            for (uint32_t v : t.v)
                if (v >= view.vertices.size) abort();
        for (const emesh::Edge& e : view.edges)
            if (e.v0 >= view.vertices.size || e.v1 >= view.vertices.size || e.f0 >= view.triangles.size) abort();
        // The render sections (1.2): all three or none, RTRI into RVTX, RMAP into VERT.
        const int present = !!view.render_vertices.data + !!view.render_map.data + !!view.render_triangles.data;
        if (present != 0 && present != 3) abort();
        if (present && (view.render_map.size != view.render_vertices.size || view.render_triangles.size != view.triangles.size))
            abort();
        for (const emesh::Triangle& t : view.render_triangles)
            for (uint32_t v : t.v)
                if (v >= view.render_vertices.size) abort();
        for (uint32_t w : view.render_map)
            if (w >= view.vertices.size) abort();
    }
    (void)emesh::validate(bytes, size);
    return 0;
}
