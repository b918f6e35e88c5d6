// write_layout.h — where each section of a file being written goes, shared by serialize() (the
// file in memory) and write_file_atomic() (the file on disk, written in parallel pieces).
#pragma once

#include <vector>

#include "emesh.h"

namespace emesh {

struct Layout {
    Header header;                     // table_hash still 0
    std::vector<SectionEntry> entries; // offsets and sizes; hashes still 0
};

// The first non-empty section that has neither data nor a generator, or nullptr: such an input
// cannot be written (write_file_atomic returns an error, serialize throws).
const SectionSource* section_without_payload(const WriteInput& input);

// Whether the render sections of `input` (WriteInput::render_*) can be written: all three or
// none, RMAP as long as RVTX, RTRI as long as TRIS, and their tags not in `sections` as well.
// The error says which rule (missing_section, size_mismatch, duplicate_section).
Error check_render_input(const WriteInput& input);

// Whether the 1.4 animation sections in `sections` can be written (write_animation_check.cpp):
// all of a group or none (missing_section), strides (bad_stride), counts against VERT, the
// render vertices and MTGT (size_mismatch), each tag once (duplicate_section). serialize() and
// write_file_atomic() call it first, so a writer refuses what open() would.
Error check_animation_input(const WriteInput& input);

// `input` with its render sections, when it has them, appended to `sections` (RVTX, RMAP, RTRI)
// and the spans cleared: the one list of sections the layout and the writers below work from.
WriteInput with_render_sections(const WriteInput& input);

// Offsets and sizes for every section, in input order, each on a 4096-byte boundary.
Layout plan_layout(const WriteInput& input);

// Puts the sections' content hashes into the table and computes the header's table_hash.
void seal_layout(Layout& layout, const std::vector<uint64_t>& section_hashes);

}  // namespace emesh
