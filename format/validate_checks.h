// validate_checks.h — the parts of validate(), one file each, and what they share. Internal to
// the format library. Each part runs only on a view whose structure and indices check_structure()
// and check_indices() accepted, so every index it follows is inside its array.
#pragma once

#include <string>

#include "checks.h"

namespace emesh::detail {

std::string num(uint64_t v);
std::string flt(double v);

// Counts the offenders of one rule and keeps the description of the first, so a section with
// millions of bad entries gives one line, and a valid file pays for no string at all.
class Tally {
public:
    Tally(ErrorCode code, std::string what) : code_(code), what_(std::move(what)) {}
    template <class Describe>
    void add(Describe&& describe) {
        if (count_++ == 0) first_ = describe();
    }
    uint64_t count() const { return count_; }
    // Adds the offenders of `later`, a tally of the same rule over entries after this one's.
    void merge(const Tally& later) {
        if (count_ == 0) first_ = later.first_;
        count_ += later.count_;
    }
    // "<count> <what> (first <first>)", when there was any.
    void report(Problems& problems) const;

private:
    ErrorCode code_;
    std::string what_;
    uint64_t count_ = 0;
    std::string first_;
};

// validate_layout.cpp: hashes, overlap, padding, reserved fields, tags, minor version, file size.
void check_layout(const View& view, Problems& problems);
// validate_vertices.cpp: finite positions, unit normals, the header's bounds and radius.
void check_vertices(const View& view, Problems& problems);
// validate_topology.cpp: TRIS and EDGE against each other, edge flags, EVOs, unused vertices.
void check_topology(const View& view, Problems& problems);
// validate_metadata.cpp: META is UTF-8 holding one JSON object whose defined keys have their types.
void check_metadata(const View& view, Problems& problems);
// validate_surface.cpp: FELD and SEED values.
void check_field(const View& view, Problems& problems);
void check_seeds(const View& view, Problems& problems);
// validate_render.cpp: RVTX, RMAP and RTRI against VERT and TRIS.
void check_render(const View& view, Problems& problems);
// validate_animation.cpp: the 1.4 sections' values, and the bind pose posed at rest against VERT.
void check_animation(const View& view, Problems& problems);

}  // namespace emesh::detail
