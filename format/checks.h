// checks.h — the checks shared by open() (fast, stops at the first problem) and validate()
// (thorough, collects every problem). Internal to the format library.
#pragma once

#include <string>
#include <vector>

#include "emesh.h"

namespace emesh::detail {

// Sections that v1 knows: their element size, and whether a file must have them.
struct KnownSection {
    uint32_t tag;
    uint32_t stride;        // the element size; with stride_step, the largest allowed
    bool required;
    uint16_t since_minor;   // the minor version that introduced the tag
    uint32_t stride_step = 0;  // not 0: any multiple of it up to `stride` (SKIN: 8 to 64)
};
const KnownSection* known_section(uint32_t tag);  // nullptr for a tag v1 does not know

// Collects problems. In first-only mode the checks stop as soon as one is recorded.
class Problems {
public:
    explicit Problems(bool first_only) : first_only_(first_only) {}
    void add(ErrorCode code, std::string message);
    bool stop() const { return first_only_ && !list_.empty(); }
    bool empty() const { return list_.empty(); }
    std::vector<Error>& list() { return list_; }

private:
    bool first_only_;
    std::vector<Error> list_;
};

// Header, table and every entry's placement, stride and size; then fills the view's spans for
// the known sections. Leaves `out` untouched unless no problem was found.
void check_structure(const uint8_t* data, size_t size, Problems& problems, View& out);

// Every vertex and face index in TRIS and EDGE in range, and EVOS as long as EDGE.
void check_indices(const View& view, Problems& problems);

// read_animation.cpp: the 1.4 sections' togetherness, counts, indices and the enumerations an
// evaluator sizes its reads by (SPEC.md, "Sections added in version 1.4").
void check_animation_structure(const View& view, Problems& problems);

}  // namespace emesh::detail
