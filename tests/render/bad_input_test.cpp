// Bad files and bad command lines: one clean error line, the contract's exit code, no crash,
// no PNG (and an existing one left as it was). emesh::open() is the gate; these pin that
// inkview uses it before anything reaches GL.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <fstream>
#include <iterator>
#include <regex>

#include <gtest/gtest.h>

#include "emesh.h"
#include "render_harness.h"
#include "test_meshes.h"

namespace inkfin_test {
namespace {

std::vector<uint8_t> sphere_bytes() {
    static const std::vector<uint8_t> bytes = to_emesh_bytes(make_uv_sphere(16, 8));
    return bytes;
}

std::string write_bytes(const std::string& name, const std::vector<uint8_t>& bytes) {
    const std::string path = scratch_dir() + name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return path;
}

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Renders `input` into an output that already holds "keep"; checks the exit code, the error
// line's shape and that the output is untouched.
void expect_clean_failure(const std::string& input, int exit_code, const std::string& needle = "") {
    const std::string out = scratch_dir() + "must_stay.png";
    { std::ofstream(out, std::ios::trunc) << "keep"; }
    RunResult run = run_inkview({input, "--headless", "-o", out, "--size", "32x32"});
    EXPECT_EQ(run.exit_code, exit_code) << run.stderr_text;
    const std::string prefix = "inkview: error: " + input + ": ";
    EXPECT_EQ(run.stderr_text.rfind(prefix, 0), 0u) << run.stderr_text;
    EXPECT_EQ(std::count(run.stderr_text.begin(), run.stderr_text.end(), '\n'), 1) << run.stderr_text;
    if (!needle.empty()) {
        EXPECT_NE(run.stderr_text.find(needle), std::string::npos) << run.stderr_text;
    }
    EXPECT_EQ(read_all(out), "keep");
}

// A file cut short after it was mapped and checked, before the upload read it (what a bake
// rewriting it in place would do at the worst moment): without the truncation guard the upload
// dies of SIGBUS; with it, one error line, exit 2, no PNG.
TEST(InkviewBadInput, FileTruncatedWhileMappedIsAnIoErrorNotACrash) {
    const std::vector<uint8_t>& bytes = sphere_bytes();
    ASSERT_GT(bytes.size(), 3u * 4096u);  // sections lie on later pages, which the cut removes
    for (const size_t cut : {size_t(0), size_t(200), size_t(4096 + 17)}) {
        const std::string input = write_bytes("shrinks.emesh", bytes);
        const std::string out = scratch_dir() + "shrinks.png";
        std::remove(out.c_str());
        RunResult run = run_program(inkview_path(), {input, "--headless", "-o", out, "--size", "32x32"},
                                    "env INKFIN_TEST_TRUNCATE_AFTER_CHECK=" + std::to_string(cut));
        EXPECT_EQ(run.exit_code, 2) << "cut at " << cut << ": " << run.stderr_text;
        EXPECT_EQ(run.stderr_text.rfind("inkview: error: " + input + ": ", 0), 0u) << run.stderr_text;
        EXPECT_NE(run.stderr_text.find("changed while being read"), std::string::npos) << run.stderr_text;
        EXPECT_EQ(std::count(run.stderr_text.begin(), run.stderr_text.end(), '\n'), 1) << run.stderr_text;
        EXPECT_FALSE(file_exists(out));
    }
}

TEST(InkviewBadInput, MissingFileIsAnIoError) {
    expect_clean_failure(scratch_dir() + "no_such.emesh", 2);
}

TEST(InkviewBadInput, DirectoryIsAnIoError) {
    expect_clean_failure(scratch_dir(), 2);
}

TEST(InkviewBadInput, TruncatedFilesAreInvalid) {
    const std::vector<uint8_t> bytes = sphere_bytes();
    for (size_t length : {size_t(0), size_t(7), size_t(64), size_t(127), size_t(4096), bytes.size() / 2,
                          bytes.size() - 1}) {
        SCOPED_TRACE("cut at " + std::to_string(length));
        expect_clean_failure(write_bytes("cut.emesh", {bytes.begin(), bytes.begin() + length}), 3);
    }
}

TEST(InkviewBadInput, WrongMagicIsInvalid) {
    std::vector<uint8_t> bytes = sphere_bytes();
    bytes[1] = 'X';
    expect_clean_failure(write_bytes("magic.emesh", bytes), 3, "magic");
}

// A model given where a baked file is wanted: the error says how to bake it.
TEST(InkviewBadInput, AModelFileIsRefusedWithHowToBakeIt) {
    const std::string obj = scratch_dir() + "unbaked.obj";
    write_obj(obj, {make_cube()});
    const RunResult run = run_inkview({obj, "--headless", "-o", scratch_dir() + "unbaked.png"});
    EXPECT_EQ(run.exit_code, 3);
    EXPECT_EQ(run.stderr_text, "inkview: error: " + obj + ": bad_magic: not an .emesh file (magic bytes differ); bake it first: "
                               "inkbake " + obj + " -o MODEL.emesh (or drop it on the window)\n");
    EXPECT_FALSE(file_exists(scratch_dir() + "unbaked.png"));
}

// A triangle index past the vertex count must be refused before any buffer is made.
TEST(InkviewBadInput, IndexOutOfRangeIsInvalid) {
    std::vector<uint8_t> bytes = sphere_bytes();
    emesh::View view;
    ASSERT_FALSE(emesh::open(bytes.data(), bytes.size(), view));
    const size_t offset = size_t(reinterpret_cast<const uint8_t*>(view.triangles.data) - bytes.data());
    const uint32_t huge = 0x7fffffff;
    std::memcpy(&bytes[offset + 4], &huge, sizeof huge);
    expect_clean_failure(write_bytes("index.emesh", bytes), 3, "index");
}

TEST(InkviewBadInput, BrokenHeaderBoundsAreInvalid) {
    std::vector<uint8_t> bytes = sphere_bytes();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&bytes[offsetof(emesh::Header, radius)], &nan, sizeof nan);
    expect_clean_failure(write_bytes("radius.emesh", bytes), 3, "radius");
}

// Single bytes of the header and section table changed (fixed seed): the file is refused or
// drawn, never a crash, and a refusal leaves no PNG.
TEST(InkviewBadInput, FlippedHeaderAndTableBytesNeverCrash) {
    const std::vector<uint8_t> clean = sphere_bytes();
    uint32_t state = 12345;
    auto next = [&] { return state = state * 1664525u + 1013904223u; };
    for (int trial = 0; trial < 24; ++trial) {
        std::vector<uint8_t> bytes = clean;
        const size_t at = next() % 320;  // the 128-byte header and the start of the table
        bytes[at] ^= uint8_t(1u << (next() % 8));
        const std::string input = write_bytes("flip.emesh", bytes);
        const std::string out = scratch_dir() + "flip.png";
        std::remove(out.c_str());
        RunResult run = run_inkview({input, "--headless", "-o", out, "--size", "32x32"});
        SCOPED_TRACE("byte " + std::to_string(at) + ": " + run.stderr_text);
        EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 3);
        EXPECT_EQ(file_exists(out), run.exit_code == 0);
    }
}

// --- Hashes: a damaged file is refused (exit 3, naming what differs), --ignore-hashes draws it.

// The table index of the section with `tag`, and where its payload starts.
struct Located {
    size_t index = 0, offset = 0, size = 0;
};
Located locate(const std::vector<uint8_t>& bytes, uint32_t tag) {
    emesh::View view;
    EXPECT_FALSE(emesh::open(bytes.data(), bytes.size(), view));
    for (size_t i = 0; i < view.sections.size; ++i)
        if (view.sections[i].tag == tag) return {i, size_t(view.sections[i].offset), size_t(view.sections[i].size)};
    ADD_FAILURE() << "no section " << emesh::tag_name(tag);
    return {};
}

std::string hex16(uint64_t value) {
    char text[24];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

// Draws `input` with --ignore-hashes: exit 0 and a picture with ink in it.
void expect_drawn_anyway(const std::string& input) {
    const std::string out = scratch_dir() + "anyway.png";
    std::remove(out.c_str());
    RunResult run = run_inkview({input, "--headless", "-o", out, "--size", "64x64", "--ignore-hashes"});
    EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    const Picture picture = read_png(out);
    ASSERT_EQ(picture.width, 64);
    long ink = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) ink += picture.is_ink(x, y);
    EXPECT_GT(ink, 0);
}

// One bit of one payload byte changed, in every required section (a change open() cannot see:
// a float's lowest bit, a triangle index swapped for another in range, an edge flag): refused,
// and the line names that section and both hashes; the flag draws it.
TEST(InkviewHashes, AFlippedPayloadByteIsRefusedNamingItsSection) {
    const std::vector<uint8_t> clean = sphere_bytes();
    struct Case {
        uint32_t tag;
        size_t at;  // byte within the payload
        uint8_t mask;
    };
    const Case cases[] = {
        {emesh::kTagVertices, 24 * 5 + 0, 0x01},  // VERT[5].position.x, lowest mantissa bit
        {emesh::kTagTriangles, 12 * 3 + 0, 0x01}, // TRIS[3].v[0] to a neighbouring vertex
        {emesh::kTagEdges, 32 * 7 + 24, emesh::kEdgeCrease},  // EDGE[7] flags
        {emesh::kTagEvos, 72 * 11 + 4, 0x01},     // EVOS[11].v0.y, lowest mantissa bit
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(emesh::tag_name(c.tag));
        std::vector<uint8_t> bytes = clean;
        const Located section = locate(bytes, c.tag);
        bytes[section.offset + c.at] ^= c.mask;
        const uint64_t now = emesh::xxh64(bytes.data() + section.offset, section.size);
        const uint64_t was = emesh::xxh64(clean.data() + section.offset, section.size);
        const std::string input = write_bytes("flipped.emesh", bytes);
        expect_clean_failure(input, 3,
                             "hash_mismatch: section " + std::to_string(section.index) + " (" + emesh::tag_name(c.tag) +
                                 "): payload hash " + hex16(now) + ", the table says " + hex16(was));
        expect_drawn_anyway(input);
    }
}

// The header and the table are covered by the header's table_hash: a section entry's own hash
// changed, or a header field, is refused as the table (the entries are then not to be trusted).
TEST(InkviewHashes, AChangedTableOrHeaderIsRefusedAsTheTable) {
    const std::vector<uint8_t> clean = sphere_bytes();
    emesh::Header header;
    std::memcpy(&header, clean.data(), sizeof header);
    const size_t entry_hash = size_t(header.table_offset) + locate(clean, emesh::kTagEvos).index * header.entry_size +
                              offsetof(emesh::SectionEntry, hash);
    for (const size_t at : {entry_hash, offsetof(emesh::Header, bbox_max)}) {
        SCOPED_TRACE("byte " + std::to_string(at));
        std::vector<uint8_t> bytes = clean;
        bytes[at] ^= 0x01;
        const std::string input = write_bytes("table.emesh", bytes);
        expect_clean_failure(input, 3,
                             "hash_mismatch: the header and section table hash to " +
                                 hex16(emesh::header_table_hash(bytes.data())) + ", header.table_hash says " +
                                 hex16(header.table_hash));
        expect_drawn_anyway(input);
    }
}

// A valid file draws as before: the same pixels with and without the check, and --profile says
// it was made.
TEST(InkviewHashes, AValidFileDrawsTheSameWithOrWithoutTheCheck) {
    std::string checked_log;
    const Picture checked = render_program_256(sphere_file(), {"--profile"}, "hash_checked.png", &checked_log);
    const Picture unchecked = render_program_256(sphere_file(), {"--ignore-hashes"}, "hash_unchecked.png");
    ASSERT_EQ(checked.width, 256);
    EXPECT_EQ(count_differing(checked, unchecked, 0), 0);
    EXPECT_NE(checked_log.find("profile: hashes checked"), std::string::npos) << checked_log;
}

TEST(InkviewBadInput, UnwritableOutputIsAnIoError) {
    const std::string out = scratch_dir() + "no_such_dir/out.png";
    RunResult run = run_inkview({sphere_file(), "--headless", "-o", out, "--size", "32x32"});
    EXPECT_EQ(run.exit_code, 2) << run.stderr_text;
    EXPECT_EQ(run.stderr_text.rfind("inkview: error: " + out + ": ", 0), 0u) << run.stderr_text;
}

// Every pass in docs/conventions.md is implemented now (marks and hatch last), so a wrong name is
// "unknown", and the message lists them.
TEST(InkviewBadCommandLine, UnknownPassesAreUsageErrors) {
    const std::string out = scratch_dir() + "never.png";
    RunResult run = run_inkview({sphere_file(), "--headless", "-o", out, "--passes", "fill,sparkle"});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.stderr_text.find("unknown pass 'sparkle'"), std::string::npos) << run.stderr_text;
    EXPECT_NE(run.stderr_text.find("marks, hatch"), std::string::npos) << run.stderr_text;
    EXPECT_FALSE(file_exists(out));
}

TEST(InkviewBadCommandLine, BadValuesAreUsageErrors) {
    const std::string out = scratch_dir() + "never.png";
    for (const std::vector<std::string>& extra :
         std::vector<std::vector<std::string>>{{"--size", "0x10"}, {"--size", "10"}, {"--view", "1"},
                                               {"--light", "0,0,0"}, {"--fit", "-1"}, {"--line-width", "0"},
                                               {"--background", "12345g"}, {"--fins", "lines"},
                                               {"--crease-angle", "200"}, {"--alpha", "nan"}}) {
        std::vector<std::string> args = {sphere_file(), "--headless", "-o", out};
        args.insert(args.end(), extra.begin(), extra.end());
        RunResult run = run_inkview(args);
        EXPECT_EQ(run.exit_code, 1) << extra[0] << " " << extra[1] << ": " << run.stderr_text;
        EXPECT_EQ(run.stderr_text.rfind("inkview: error: ", 0), 0u) << run.stderr_text;
    }
    EXPECT_FALSE(file_exists(out));
}

// --msaa above what the GL has is a usage error naming the limit, said before anything is
// uploaded or drawn (today's llvmpipe has 4); a GL with 8 or more samples draws it.
TEST(InkviewBadCommandLine, MsaaAboveTheGlsLimitIsAUsageError) {
    const std::string out = scratch_dir() + "msaa16.png";
    RunResult run = run_inkview({sphere_file(), "--headless", "-o", out, "--size", "32x32", "--msaa", "8"});
    if (run.exit_code == 0) GTEST_SKIP() << "this GL has 8 samples per pixel";
    EXPECT_EQ(run.exit_code, 1) << run.stderr_text;
    EXPECT_TRUE(std::regex_match(run.stderr_text,
                                 std::regex("inkview: error: --msaa: this GL has at most [0-9]+ samples per "
                                            "pixel, got 8 \\(use --msaa [0-9]+\\)\n")))
        << run.stderr_text;
    EXPECT_FALSE(file_exists(out));
}

TEST(InkviewBadCommandLine, VersionNeedsNoFile) {
    // (What it prints is checked in-process: logic_test.cpp, VersionSaysProgramFormatAndRevision.)
    RunResult run = run_inkview({"--version"});
    EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    EXPECT_EQ(run.stderr_text, "");
}

}  // namespace
}  // namespace inkfin_test
