// The OBJ parser cut into chunks (parsed on several cores) must give exactly what one pass
// gives: the same soup, the same warnings, the same error with the same line number. Inputs are
// built to put the hard cases across chunk boundaries: negative indices reaching into earlier
// chunks, faces before their vertices, continued lines, CR LF and lone CR, broken normal
// indices, unknown statements, and errors in a later chunk; then every OBJ of the test data.
#include <dirent.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>

#include "importers.h"

namespace {

using inkbake::ImportError;
using inkbake::PolygonSoup;

bool same_floats(const std::vector<inkbake::Vec3f>& a, const std::vector<inkbake::Vec3f>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

// Parses `text` in one piece and in several, and compares everything.
void expect_chunk_count_irrelevant(const std::string& text, const std::string& what) {
    PolygonSoup whole;
    const ImportError whole_error = inkbake::parse_obj_text(text, whole, 1);
    for (size_t chunks : {2, 3, 7, 64}) {
        PolygonSoup cut;
        const ImportError cut_error = inkbake::parse_obj_text(text, cut, chunks);
        SCOPED_TRACE(what + ", " + std::to_string(chunks) + " chunks");
        ASSERT_EQ(cut_error.kind, whole_error.kind) << cut_error.message << " vs " << whole_error.message;
        EXPECT_EQ(cut_error.message, whole_error.message);
        if (whole_error) continue;
        EXPECT_TRUE(same_floats(cut.positions, whole.positions));
        EXPECT_TRUE(same_floats(cut.normals, whole.normals));
        EXPECT_EQ(cut.face_offsets, whole.face_offsets);
        EXPECT_EQ(cut.corner_position, whole.corner_position);
        EXPECT_EQ(cut.corner_normal, whole.corner_normal);
        EXPECT_EQ(cut.warnings, whole.warnings);
    }
}

// A strip of quads whose faces use negative indices; `every` lines a face is continued over
// two lines, and `line_end` separates lines.
std::string strip(int quads, const std::string& line_end, int every = 0) {
    std::ostringstream out;
    for (int i = 0; i <= quads; ++i) {
        out << "v " << i << " 0 0" << line_end << "v " << i << " 1 0" << line_end << "vn 0 0 1" << line_end;
        if (i == 0) continue;
        if (every && i % every == 0) out << "f -4//-2 -2//-1 \\" << line_end << "  -1//-1 -3//-2" << line_end;
        else out << "f -4//-2 -2//-1 -1//-1 -3//-2" << line_end;
    }
    return out.str();
}

TEST(ObjChunks, NegativeIndicesAcrossChunks) {
    expect_chunk_count_irrelevant(strip(400, "\n"), "LF");
    expect_chunk_count_irrelevant(strip(400, "\r\n"), "CR LF");
    expect_chunk_count_irrelevant(strip(400, "\r"), "lone CR");
}

TEST(ObjChunks, ContinuedLinesAtEveryBoundary) {
    expect_chunk_count_irrelevant(strip(300, "\n", 2), "every other face continued");
    expect_chunk_count_irrelevant(strip(300, "\r\n", 1), "every face continued, CR LF");
}

TEST(ObjChunks, FacesBeforeTheirVertices) {
    std::ostringstream out;
    for (int i = 0; i < 300; ++i) out << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
    for (int i = 0; i < 900; ++i) out << "v " << i << " " << i % 7 << " 0\n";
    expect_chunk_count_irrelevant(out.str(), "faces first");
    expect_chunk_count_irrelevant(out.str() + "f 1 2 901\n", "forward index out of range at the end");
}

TEST(ObjChunks, WarningsAddUpInFileOrder) {
    std::ostringstream out;
    for (int i = 0; i < 200; ++i) {
        out << "v " << i << " 0 0\nv " << i << " 1 0\nv " << i << " 0 1\n";
        if (i % 50 == 7) out << "weird" << i << " statement\n";
        if (i % 40 == 3) out << "l 1 2\np 1\nf 1 2\n";
        out << "f -1 -2 -3//" << (i == 150 ? "9" : "") << "\n";
    }
    expect_chunk_count_irrelevant(out.str(), "unknown statements, lines, points, short faces, a broken normal");
}

TEST(ObjChunks, AnErrorInALaterChunkNamesTheSameLine) {
    std::string text = strip(500, "\n");
    const size_t at = text.size() * 4 / 5;
    text.insert(text.find('\n', at) + 1, "v 1 2 banana\n");
    expect_chunk_count_irrelevant(text, "bad number late in the file");
    std::string negative = strip(500, "\n");
    negative.insert(negative.find('\n', negative.size() / 2) + 1, "f -1 -2 -99999\n");
    expect_chunk_count_irrelevant(negative, "negative index beyond the start");
}

TEST(ObjChunks, AppendingToASoupThatHoldsAnotherFile) {
    const std::string first = strip(20, "\n"), second = strip(300, "\n", 3);
    PolygonSoup whole, cut;
    ASSERT_FALSE(inkbake::parse_obj_text(first, whole, 1));
    ASSERT_FALSE(inkbake::parse_obj_text(first, cut, 1));
    ASSERT_FALSE(inkbake::parse_obj_text(second, whole, 1));
    ASSERT_FALSE(inkbake::parse_obj_text(second, cut, 5));
    EXPECT_TRUE(same_floats(cut.positions, whole.positions));
    EXPECT_EQ(cut.face_offsets, whole.face_offsets);
    EXPECT_EQ(cut.corner_position, whole.corner_position);
    EXPECT_EQ(cut.corner_normal, whole.corner_normal);
}

TEST(ObjChunks, EveryObjOfTheTestData) {
    int files = 0;
    for (const char* folder : {"real", "bad/tinyobjloader", "bad/assimp", "bad/CesiumGS-obj2gltf"}) {
        const std::string dir = std::string(INKFIN_TESTDATA_DIR) + "/" + folder;
        DIR* listing = opendir(dir.c_str());
        if (!listing) continue;
        while (dirent* entry = readdir(listing)) {
            const std::string name = entry->d_name;
            if (name.size() < 4 || name.substr(name.size() - 4) != ".obj") continue;
            std::ifstream in(dir + "/" + name, std::ios::binary);
            const std::string text((std::istreambuf_iterator<char>(in)), {});
            expect_chunk_count_irrelevant(text, name);
            ++files;
        }
        closedir(listing);
    }
    if (files == 0) GTEST_SKIP() << "no test data OBJ files under " << INKFIN_TESTDATA_DIR;
}

}  // namespace
