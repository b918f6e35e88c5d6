// The 1.3 SNRM section (issue 13: shape simplification): octahedral words that decode to the
// normals they encode and are the bits GLSL's packSnorm2x16 makes, levels of the drawn vertices
// (RVTX when present, else VERT) that open() checks whole, files stamped 1.3, and a fuzz seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>

#include "emesh.h"
#include "sample_files.h"

using emesh::ErrorCode;
using format_test::AlignedBytes;
using format_test::listing;
using format_test::open_bytes;
using format_test::validate_bytes;

namespace {

double angle_deg(const float a[3], const double b[3]) {
    const double la = std::sqrt(double(a[0]) * a[0] + double(a[1]) * a[1] + double(a[2]) * a[2]);
    const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
    return std::acos(std::fmin(1.0, std::fmax(-1.0, c))) * 180.0 / M_PI;
}

// `levels` levels of `count` words: level l of vertex v points along axis (v + l) % 3, its sign
// by level, so a test can tell levels and vertices apart after a round trip.
std::vector<uint32_t> axis_words(size_t count, size_t levels) {
    std::vector<uint32_t> words;
    for (size_t l = 0; l < levels; ++l)
        for (size_t v = 0; v < count; ++v) {
            float n[3] = {0, 0, 0};
            n[(v + l) % 3] = l % 2 ? -1.0f : 1.0f;
            words.push_back(emesh::encode_octahedral(n));
        }
    return words;
}

std::vector<uint8_t> cube_with_smoothed(const std::vector<uint32_t>& words) {
    return emesh::serialize(format_test::cube_input({{emesh::kTagSmoothedNormals, 4, words.size(), words.data()}}));
}

}  // namespace

// The packSnorm2x16 bits, worked out by hand: +X is (1, 0) on the square, -Z folds to the
// corner (1, 1), and 1 is 32767, -1 is -32767 (0x8001).
TEST(SmoothedNormals, OctahedralWordsAreThePackSnorm2x16Bits) {
    const float x[3] = {1, 0, 0}, minus_y[3] = {0, -1, 0}, z[3] = {0, 0, 1}, minus_z[3] = {0, 0, -1};
    EXPECT_EQ(emesh::encode_octahedral(x), 0x00007FFFu);
    EXPECT_EQ(emesh::encode_octahedral(minus_y), 0x80010000u);
    EXPECT_EQ(emesh::encode_octahedral(z), 0x00000000u);
    EXPECT_EQ(emesh::encode_octahedral(minus_z), 0x7FFF7FFFu);
    const float zero[3] = {0, 0, 0}, nan[3] = {NAN, 0, 0};
    EXPECT_EQ(emesh::encode_octahedral(zero), 0u) << "a zero vector encodes +Z";
    EXPECT_EQ(emesh::encode_octahedral(nan), 0u);
    float d[3];
    emesh::decode_octahedral(0x7FFF7FFFu, d);
    EXPECT_FLOAT_EQ(d[2], -1.0f);
}

TEST(SmoothedNormals, EveryDirectionRoundTripsWithinAHundredthOfADegree) {
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double n[3] = {g(rng), g(rng), g(rng)};
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const float f[3] = {float(n[0] / len), float(n[1] / len), float(n[2] / len)};
        float back[3];
        emesh::decode_octahedral(emesh::encode_octahedral(f), back);
        EXPECT_NEAR(back[0] * back[0] + back[1] * back[1] + back[2] * back[2], 1.0f, 1e-5f);
        worst = std::fmax(worst, angle_deg(back, n));
    }
    EXPECT_LT(worst, 0.01);
    std::printf("[ octahedral ] 200000 random directions: worst %.5f degrees\n", worst);
}

TEST(SmoothedNormals, EveryWordDecodesToAUnitVector) {
    for (uint64_t w = 0; w <= 0xFFFFFFFFull; w += 65521) {  // a prime step through all words
        float n[3];
        emesh::decode_octahedral(uint32_t(w), n);
        ASSERT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-5f) << std::hex << w;
    }
}

TEST(SmoothedNormals, LevelsOfTheWeldedVerticesRoundTripInAOnePointThreeFile) {
    const std::vector<uint32_t> words = axis_words(8, 3);  // the cube's 8 vertices
    const std::vector<uint8_t> bytes = cube_with_smoothed(words);
    AlignedBytes file(bytes);
    emesh::View view;
    const emesh::Error e = emesh::open(file.data(), file.size, view);
    ASSERT_FALSE(e) << e.message;
    EXPECT_EQ(view.header->minor, 3);
    EXPECT_EQ(view.drawn_vertex_count(), 8u);
    ASSERT_EQ(view.smoothed_levels(), 3u);
    for (size_t l = 0; l < 3; ++l)
        for (size_t v = 0; v < 8; ++v) {
            float n[3];
            emesh::decode_octahedral(view.smoothed_normals[l * 8 + v], n);
            EXPECT_FLOAT_EQ(n[(v + l) % 3], l % 2 ? -1.0f : 1.0f) << "level " << l << " vertex " << v;
        }
    const std::vector<emesh::Error> problems = validate_bytes(bytes);
    EXPECT_TRUE(problems.empty()) << listing(problems);
}

TEST(SmoothedNormals, WithRenderVerticesTheLevelsAreOfTheRenderVertices) {
    const std::vector<uint32_t> words = axis_words(24, 2);  // the split cube's 24 render vertices
    emesh::WriteInput in = format_test::split_cube_input();
    in.sections.push_back({emesh::kTagSmoothedNormals, 4, words.size(), words.data()});
    const std::vector<uint8_t> bytes = emesh::serialize(in);
    AlignedBytes file(bytes);
    emesh::View view;
    ASSERT_FALSE(emesh::open(file.data(), file.size, view));
    EXPECT_EQ(view.smoothed_levels(), 2u);
    EXPECT_TRUE(validate_bytes(bytes).empty()) << listing(validate_bytes(bytes));

    // 2 levels of the 8 welded vertices are not whole levels of the 24 drawn ones.
    const std::vector<uint32_t> welded = axis_words(8, 2);
    in = format_test::split_cube_input();
    in.sections.push_back({emesh::kTagSmoothedNormals, 4, welded.size(), welded.data()});
    EXPECT_THROW(emesh::serialize(in), std::invalid_argument);
}

// What open() refuses: anything but 1 to 8 whole levels (a GPU reads level * count + v).
TEST(SmoothedNormals, PartLevelsNoLevelsAndTooManyLevelsAreRefused) {
    for (size_t entries : {size_t(7), size_t(9), size_t(8 * 9), size_t(0)}) {
        const std::vector<uint32_t> words(entries, 0u);
        EXPECT_THROW(cube_with_smoothed(words), std::invalid_argument) << entries << " entries";
        // The same bytes made past the writer's check: the reader refuses them too.
        emesh::WriteInput in = format_test::cube_input();
        const std::vector<uint32_t> one_level = axis_words(8, 1);
        in.sections.push_back({emesh::kTagSmoothedNormals, 4, one_level.size(), one_level.data()});
        std::vector<uint8_t> bytes = emesh::serialize(in);
        const emesh::Header& h = *reinterpret_cast<const emesh::Header*>(bytes.data());
        for (uint32_t i = 0; i < h.section_count; ++i) {
            auto* entry = reinterpret_cast<emesh::SectionEntry*>(bytes.data() + h.table_offset + i * h.entry_size);
            if (entry->tag != emesh::kTagSmoothedNormals) continue;
            entry->count = entries;
            entry->size = entries * 4;
        }
        format_test::rehash_table(bytes);
        const emesh::Error e = open_bytes(bytes);
        EXPECT_EQ(e.code, ErrorCode::size_mismatch) << entries << " entries: " << e.message;
        if (entries) {
            EXPECT_NE(e.message.find("SNRM"), std::string::npos) << e.message;
        }
    }
}

TEST(SmoothedNormals, AStrideOtherThanFourIsRefused) {
    const std::vector<uint32_t> words = axis_words(8, 2);
    emesh::WriteInput in = format_test::cube_input({{emesh::kTagSmoothedNormals, 8, 8, words.data()}});
    const emesh::Error e = open_bytes(emesh::serialize(in));
    EXPECT_EQ(e.code, ErrorCode::bad_stride) << e.message;
}

TEST(SmoothedNormals, AOnePointThreeFileStampedOnePointTwoIsTheWrongMinor) {
    std::vector<uint8_t> bytes = cube_with_smoothed(axis_words(8, 1));
    reinterpret_cast<emesh::Header*>(bytes.data())->minor = 2;
    format_test::rehash_table(bytes);
    bool wrong_minor = false;
    for (const emesh::Error& e : validate_bytes(bytes)) wrong_minor |= e.code == ErrorCode::wrong_minor;
    EXPECT_TRUE(wrong_minor) << listing(validate_bytes(bytes));
}

TEST(SmoothedNormals, MetaSimplifyScalesMustBeAnArrayOfNumbers) {
    for (const char* meta : {"{\"options\":{\"simplify_scales\":[0.02,0.05]}}", "{\"options\":{\"simplify_scales\":0.02}}",
                             "{\"options\":{\"simplify_scales\":[\"a\"]}}"}) {
        const std::string text = meta;
        const std::vector<uint32_t> words = axis_words(8, 2);
        emesh::WriteInput in = format_test::cube_input({{emesh::kTagSmoothedNormals, 4, words.size(), words.data()}});
        for (emesh::SectionSource& section : in.sections)
            if (section.tag == emesh::kTagMetadata) section.count = text.size(), section.data = text.data();
        const std::vector<uint8_t> bytes = emesh::serialize(in);
        bool type_error = false;
        for (const emesh::Error& e : validate_bytes(bytes)) type_error |= e.code == ErrorCode::metadata_type;
        EXPECT_EQ(type_error, text.find("[0.02") == std::string::npos) << text;
    }
}

// The scales META names must be SNRM's: one per level, positive, increasing.
TEST(SmoothedNormals, MetaSimplifyScalesMustNameEachLevelInOrder) {
    const struct {
        const char* scales;
        bool valid;
    } cases[] = {{"[0.02,0.05]", true},  {"[0.02]", false},      {"[0.02,0.05,0.1]", false},
                 {"[0.05,0.02]", false}, {"[0.02,0.02]", false}, {"[-1,2]", false}, {"[0,1]", false}};
    const std::vector<uint32_t> words = axis_words(8, 2);
    for (const auto& c : cases) {
        const std::string text = std::string("{\"options\":{\"simplify_scales\":") + c.scales + "}}";
        emesh::WriteInput in = format_test::cube_input({{emesh::kTagSmoothedNormals, 4, words.size(), words.data()}});
        for (emesh::SectionSource& section : in.sections)
            if (section.tag == emesh::kTagMetadata) section.count = text.size(), section.data = text.data();
        const std::vector<emesh::Error> problems = validate_bytes(emesh::serialize(in));
        bool mismatch = false;
        for (const emesh::Error& e : problems) mismatch |= e.code == ErrorCode::smoothed_scales_mismatch;
        EXPECT_EQ(mismatch, !c.valid) << c.scales << "\n" << listing(problems);
        EXPECT_EQ(problems.empty(), c.valid) << c.scales << "\n" << listing(problems);
    }
}

// tests/fuzz/seeds/emesh holds a 1.3 file built here (INKFIN_WRITE_SEEDS=1 rewrites it).
TEST(SmoothedNormals, TheFuzzSeedIsThisFileAndValid) {
    const std::vector<uint32_t> words = axis_words(24, 3);
    emesh::WriteInput in = format_test::split_cube_input();
    in.sections.push_back({emesh::kTagSmoothedNormals, 4, words.size(), words.data()});
    const std::vector<uint8_t> bytes = emesh::serialize(in);
    const std::string path = std::string(INKFIN_TESTS_DIR) + "/fuzz/seeds/emesh/split_cube_smoothed.emesh";
    if (std::getenv("INKFIN_WRITE_SEEDS"))
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    std::ifstream in_file(path, std::ios::binary);
    const std::string stored{std::istreambuf_iterator<char>(in_file), std::istreambuf_iterator<char>()};
    EXPECT_EQ(stored, std::string(bytes.begin(), bytes.end())) << path << " differs from what the test builds";
    EXPECT_TRUE(validate_bytes(bytes).empty()) << listing(validate_bytes(bytes));
    EXPECT_EQ(reinterpret_cast<const emesh::Header*>(bytes.data())->minor, 3);
}
