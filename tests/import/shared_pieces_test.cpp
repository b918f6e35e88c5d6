// shared_pieces_test.cpp — PolygonSoup::add_polygon, file reading and text scanning.
#include <unistd.h>

#include <cmath>

#include "file_bytes.h"
#include "import_test_support.h"
#include "text_scan.h"
#include "truncation_guard.h"

namespace inkbake::testing {
namespace {

TEST(PolygonSoup, NormalsColumnStaysEmptyUntilAPolygonBringsNormals) {
    PolygonSoup soup;
    const uint32_t a[] = {0, 1, 2};
    const uint32_t b[] = {2, 1, 3, 4};
    const uint32_t b_normals[] = {7, kNoNormal, 8, 9};
    soup.add_polygon(a, nullptr, 3);
    EXPECT_TRUE(soup.corner_normal.empty());
    soup.add_polygon(b, b_normals, 4);
    soup.add_polygon(a, nullptr, 3);
    EXPECT_EQ(soup.polygon_count(), 3u);
    EXPECT_EQ(soup.face_offsets, (std::vector<uint32_t>{0, 3, 7, 10}));
    EXPECT_EQ(soup.corner_position, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3, 4, 0, 1, 2}));
    EXPECT_EQ(soup.corner_normal,
              (std::vector<uint32_t>{kNoNormal, kNoNormal, kNoNormal, 7, kNoNormal, 8, 9, kNoNormal,
                                     kNoNormal, kNoNormal}));
}

TEST(FileBytes, ReadsWholeFilesAndHeads) {
    ScratchDir dir;
    std::string big(300000, 'x');
    big[299999] = 'y';
    const std::string path = dir.write("big", big);
    std::string bytes;
    ASSERT_FALSE(read_file_bytes(path, bytes));
    EXPECT_EQ(bytes, big);
    FileBytes file;
    ASSERT_FALSE(read_file_bytes(path, file));
    EXPECT_EQ(file.view(), big);
    ASSERT_FALSE(read_file_bytes(dir.write("small", "abc"), file));
    EXPECT_EQ(file.view(), "abc");
    std::string head;
    uint64_t size = 0;
    ASSERT_FALSE(read_file_head(path, 10, head, size));
    EXPECT_EQ(head, "xxxxxxxxxx");
    EXPECT_EQ(size, 300000u);
    ASSERT_FALSE(read_file_bytes(dir.write("empty", ""), bytes));
    EXPECT_EQ(bytes, "");
    ImportError error = read_file_bytes(dir.path("absent"), bytes);
    EXPECT_EQ(error.kind, ImportError::io);
    EXPECT_EQ(error.message, "cannot open: No such file or directory");
}

// Files of 1 MiB and more are mapped, not read: the same bytes, and a file truncated while it is
// parsed reads as zeros past the cut (no SIGBUS, with the guard the programs install) and is
// reported by check_unchanged(), which import_file() calls after every parse.
TEST(FileBytes, BigFilesAreMappedAndATruncationWhileParsingIsReported) {
    emesh::install_truncation_guard();
    ScratchDir dir;
    std::string big(3 << 20, 'v');
    big.back() = 'z';
    const std::string path = dir.write("big.obj", big);
    FileBytes file;
    ASSERT_FALSE(read_file_bytes(path, file));
    EXPECT_EQ(file.view(), big);
    EXPECT_FALSE(file.check_unchanged());
    ASSERT_EQ(truncate(path.c_str(), 1 << 20), 0);
    const std::string_view view = file.view();
    EXPECT_EQ(view[(1 << 20) - 1], 'v');
    EXPECT_EQ(view[view.size() - 1], '\0') << "past the cut the guard maps zeros";
    ImportError error = file.check_unchanged();
    EXPECT_EQ(error.kind, ImportError::io);
    EXPECT_NE(error.message.find("changed while being read"), std::string::npos) << error.message;
}

TEST(FileBytes, TextEncodings) {
    auto decode = [](const std::string& bytes, std::string& text) {
        std::string converted;
        std::string_view view;
        ImportError error = decode_text(bytes, converted, view);
        text = std::string(view);
        return error;
    };
    std::string text;
    ASSERT_FALSE(decode("\xEF\xBB\xBFv 1", text));
    EXPECT_EQ(text, "v 1");
    // "é" (U+00E9) and "𝄞" (U+1D11E, a surrogate pair) become UTF-8; a lone surrogate, U+FFFD.
    ASSERT_FALSE(decode(std::string("\xFF\xFE"
                                    "a\0\xE9\0\x34\xD8\x1E\xDD\x00\xD8z\0",
                                    14),
                        text));
    EXPECT_EQ(text, "a\xC3\xA9\xF0\x9D\x84\x9E\xEF\xBF\xBDz");
    ASSERT_FALSE(decode(std::string("\xFE\xFF\0a\0b", 6), text));
    EXPECT_EQ(text, "ab");
    ASSERT_FALSE(decode("plain", text));
    EXPECT_EQ(text, "plain");
    ImportError error = decode(std::string("ab\0", 3), text);
    EXPECT_EQ(error.message, "not a text file (NUL byte at offset 2)");
    error = decode(std::string("\xFE\xFF\0a\0\0", 6), text);  // U+0000 in UTF-16
    EXPECT_EQ(error.message, "not a text file (NUL byte at offset 1)");
    error = decode(std::string("\xEF\xBB\xBF\0", 4), text);
    EXPECT_EQ(error.message, "not a text file (NUL byte at offset 0)");
}

TEST(TextScan, ParseFloatTakesWholeWordsOnly) {
    float v = 0;
    for (const char* bad : {"", "+", "-", ".", "e5", "1e", "1e+", "0x1p3", "1,5", "1.5f", "++1",
                            "+-1", "1.#", "1.#XYZ", "#INF", " 1"}) {
        EXPECT_FALSE(text::parse_float(bad, v)) << bad;
    }
    struct Good {
        const char* text;
        float value;
    };
    for (const Good& g :
         {Good{"0", 0}, Good{"-2.5", -2.5f}, Good{"+.25", 0.25f}, Good{"7.", 7}, Good{"1e3", 1000},
          Good{"1E-2", 0.01f}, Good{"3.4028235e38", 3.4028235e38f}, Good{"1e-45", 1e-45f}}) {
        ASSERT_TRUE(text::parse_float(g.text, v)) << g.text;
        EXPECT_EQ(v, g.value) << g.text;
    }
    ASSERT_TRUE(text::parse_float("-1e-9999", v));
    EXPECT_EQ(v, 0.0f);
    EXPECT_TRUE(std::signbit(v));
    ASSERT_TRUE(text::parse_float("-1e99999999999999999999", v));
    EXPECT_EQ(v, -INFINITY);
    ASSERT_TRUE(text::parse_float("0.001e3", v));
    EXPECT_EQ(v, 1.0f);
}

TEST(TextScan, ParseInt64) {
    int64_t v = 0;
    ASSERT_TRUE(text::parse_int64("+42", v));
    EXPECT_EQ(v, 42);
    ASSERT_TRUE(text::parse_int64("-7", v));
    EXPECT_EQ(v, -7);
    ASSERT_TRUE(text::parse_int64("4611686018427387904", v));  // 2^62, the limit
    EXPECT_EQ(v, int64_t{1} << 62);
    for (const char* bad :
         {"", "-", "+", "1.0", "1e3", "0x10", "4611686018427387905", "99999999999999999999999"}) {
        EXPECT_FALSE(text::parse_int64(bad, v)) << bad;
    }
}

TEST(TextScan, LineReaderHandlesEveryLineBreak) {
    const std::string text = "a\nb\r\nc\rd\r\r\ne";
    text::LineReader lines(text.data(), text.data() + text.size());
    std::string_view line;
    std::vector<std::string> seen;
    while (lines.next(line)) seen.emplace_back(line);
    EXPECT_EQ(seen, (std::vector<std::string>{"a", "b", "c", "d", "", "e"}));
    EXPECT_EQ(lines.line_number(), 6u);
}

TEST(TextScan, StreamReaderCountsLines) {
    const std::string text = "a b\r\n\r\n c\rd\n";
    text::StreamReader words(text.data(), text.data() + text.size());
    std::string_view word;
    std::vector<std::pair<std::string, size_t>> seen;
    while (words.next(word)) seen.emplace_back(std::string(word), words.line());
    EXPECT_EQ(seen, (std::vector<std::pair<std::string, size_t>>{
                        {"a", 1}, {"b", 1}, {"c", 3}, {"d", 4}}));
}

TEST(TextScan, QuotedKeepsMessagesPrintable) {
    EXPECT_EQ(text::quoted("ok"), "'ok'");
    EXPECT_EQ(text::quoted(std::string("a\x1b[31m", 6)), "'a?[31m'");
    EXPECT_EQ(text::quoted(std::string(50, 'x')), "'" + std::string(40, 'x') + "...'");
}

}  // namespace
}  // namespace inkbake::testing
