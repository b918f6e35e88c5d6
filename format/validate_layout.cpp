// validate_layout.cpp — the file as bytes: hashes, overlap, zero padding, zero reserved fields,
// tags, the minor version and the file size.
#include <algorithm>

#include "validate_checks.h"
#include "verify_hashes.h"
#include "validate_parallel.h"

namespace emesh::detail {
namespace {

const SectionEntry& entry_at(const View& view, uint32_t i) {
    const Header& h = *view.header;
    return *reinterpret_cast<const SectionEntry*>(view.base + h.table_offset + uint64_t(i) * h.entry_size);
}

std::string entry_name(uint32_t i, uint32_t tag) { return "section " + num(i) + " (" + tag_name(tag) + ")"; }

bool all_zero(const uint8_t* p, uint64_t n) {
    for (uint64_t i = 0; i < n; ++i)
        if (p[i]) return false;
    return true;
}

void check_hashes(const View& view, Problems& problems) {
    const Header& h = *view.header;
    const uint64_t table_hash = header_table_hash(view.base);
    if (table_hash != h.table_hash)
        problems.add(ErrorCode::hash_mismatch, "the header and section table hash to " + hash_hex(table_hash) +
                                                   ", header.table_hash says " + hash_hex(h.table_hash));
    // One task per section (XXH64 is sequential within one), the big ones first.
    std::vector<uint32_t> order(h.section_count);
    for (uint32_t i = 0; i < h.section_count; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return entry_at(view, a).size > entry_at(view, b).size; });
    std::vector<uint64_t> hashes(h.section_count);
    uint64_t total = 0;
    for (uint32_t i = 0; i < h.section_count; ++i) total += entry_at(view, i).size;
    run_tasks(order.size(), total, [&](size_t k) {
        const SectionEntry& e = entry_at(view, order[k]);
        hashes[order[k]] = xxh64(view.base + e.offset, size_t(e.size));
    });
    for (uint32_t i = 0; i < h.section_count; ++i) {
        const SectionEntry& e = entry_at(view, i);
        const uint64_t hash = hashes[i];
        if (hash != e.hash)
            problems.add(ErrorCode::hash_mismatch,
                         entry_name(i, e.tag) + ": payload hash " + hash_hex(hash) + ", the table says " + hash_hex(e.hash));
    }
}

// Minors this library knows (1.0 to 1.3) have nothing in their flags and reserved fields, and
// nothing in the bytes of a header or an entry longer than the fields they define; a later
// minor may use all of these (SPEC.md, version policy).
void check_reserved(const View& view, Problems& problems) {
    const Header& h = *view.header;
    if (h.minor > kMinorVersion) return;
    if (h.flags || h.reserved0 || h.reserved1 || !all_zero(h.reserved2, sizeof h.reserved2))
        problems.add(ErrorCode::reserved_not_zero, "header flags or reserved fields are not zero in a 1." +
                                                       num(h.minor) + " file");
    if (!all_zero(view.base + sizeof(Header), h.header_size - sizeof(Header)))
        problems.add(ErrorCode::reserved_not_zero, "header bytes past the first " + num(sizeof(Header)) +
                                                       " are not zero in a 1." + num(h.minor) + " file");
    for (uint32_t i = 0; i < h.section_count; ++i) {
        const SectionEntry& e = entry_at(view, i);
        const uint8_t* extra = reinterpret_cast<const uint8_t*>(&e) + sizeof(SectionEntry);
        if (e.flags || e.reserved || !all_zero(extra, h.entry_size - sizeof(SectionEntry)))
            problems.add(ErrorCode::reserved_not_zero, entry_name(i, e.tag) + ": flags " + num(e.flags) +
                                                           " or reserved fields are not zero in a 1." +
                                                           num(h.minor) + " file");
    }
}

// Tags are four printable ASCII characters; the minor is the lowest the known sections need
// (any later minor may add sections of its own, so there only "at least" is checked).
void check_tags_and_minor(const View& view, Problems& problems) {
    const Header& h = *view.header;
    uint16_t needed = 0;
    uint32_t needing_tag = 0;  // a tag of the minor `needed`, to name in the message
    for (uint32_t i = 0; i < h.section_count; ++i) {
        const SectionEntry& e = entry_at(view, i);
        for (int k = 0; k < 4; ++k) {
            const uint8_t c = uint8_t(e.tag >> (8 * k));
            if (c < 0x20 || c > 0x7E) {
                problems.add(ErrorCode::bad_tag, entry_name(i, e.tag) + ": the tag is not four printable ASCII characters");
                break;
            }
        }
        if (minor_version_of_tag(e.tag) > needed) needed = minor_version_of_tag(e.tag), needing_tag = e.tag;
    }
    if (h.minor < needed || (h.minor <= kMinorVersion && h.minor != needed))
        problems.add(ErrorCode::wrong_minor, "minor version " + num(h.minor) + ", the sections need 1." + num(needed) +
                                                 (needed ? " (" + tag_name(needing_tag) + " is a 1." + num(needed) + " section)"
                                                         : std::string(" (no section of a later minor than 1.0)")));
}

// Byte ranges that must not overlap (the header, the table and every non-empty payload); every
// byte outside them is padding and must be zero.
void check_ranges_and_padding(const View& view, Problems& problems) {
    const Header& h = *view.header;
    if (h.file_size % kSectionAlignment != 0)
        problems.add(ErrorCode::file_size_unaligned, "file_size " + num(h.file_size) + " is not a multiple of " +
                                                         num(kSectionAlignment));
    struct Range {
        uint64_t begin, end;
        uint32_t entry;  // table index, or kNoIndex for the header and the table
        const char* what;
    };
    std::vector<Range> ranges = {{0, h.header_size, kNoIndex, "header"},
                                 {h.table_offset, h.table_offset + uint64_t(h.section_count) * h.entry_size, kNoIndex,
                                  "section table"}};
    for (uint32_t i = 0; i < h.section_count; ++i) {
        const SectionEntry& e = entry_at(view, i);
        if (e.size) ranges.push_back({e.offset, e.offset + e.size, i, nullptr});
    }
    auto name = [&](const Range& r) { return r.what ? std::string(r.what) : entry_name(r.entry, entry_at(view, r.entry).tag); };
    std::sort(ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.begin < b.begin; });
    for (size_t i = 1; i < ranges.size(); ++i)
        if (ranges[i].begin < ranges[i - 1].end)
            problems.add(ErrorCode::section_overlap, name(ranges[i]) + " [" + num(ranges[i].begin) + ", " +
                                                         num(ranges[i].end) + ") overlaps " + name(ranges[i - 1]) +
                                                         " [" + num(ranges[i - 1].begin) + ", " +
                                                         num(ranges[i - 1].end) + ")");
    uint64_t cursor = 0, nonzero = 0, first_nonzero = 0;
    auto scan_gap = [&](uint64_t begin, uint64_t end) {
        for (uint64_t b = begin; b < end; ++b)
            if (view.base[b] != 0 && nonzero++ == 0) first_nonzero = b;
    };
    for (const Range& r : ranges) {
        if (r.begin > cursor) scan_gap(cursor, r.begin);
        cursor = std::max(cursor, r.end);
    }
    scan_gap(cursor, view.base_size);
    if (nonzero)
        problems.add(ErrorCode::padding_not_zero, num(nonzero) + " padding bytes are not zero (first at offset " +
                                                      num(first_nonzero) + ")");
}

}  // namespace

void check_layout(const View& view, Problems& problems) {
    check_hashes(view, problems);
    check_reserved(view, problems);
    check_tags_and_minor(view, problems);
    check_ranges_and_padding(view, problems);
}

}  // namespace emesh::detail
