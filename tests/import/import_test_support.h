// import_test_support.h — writing test inputs to a scratch folder and reading soups back.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "importers.h"

namespace inkbake::testing {

// A fresh folder per test, removed afterwards.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string("inkfin-import-") + info->test_suite_name() + "-" +
                           info->name() + "-" + std::to_string(::getpid());
        for (char& c : name) {
            if (c == '/') c = '_';
        }
        path_ = std::filesystem::temp_directory_path() / name;
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    std::string write(const std::string& name, const std::string& bytes) const {
        const std::filesystem::path full = path_ / name;
        std::filesystem::create_directories(full.parent_path());
        const std::string file = full.string();
        FILE* f = std::fopen(file.c_str(), "wb");
        EXPECT_NE(f, nullptr) << file;
        if (f != nullptr) {
            EXPECT_EQ(std::fwrite(bytes.data(), 1, bytes.size(), f), bytes.size());
            std::fclose(f);
        }
        return file;
    }
    std::string path(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

using Importer = ImportError (*)(const std::string&, PolygonSoup&);

struct Imported {
    ImportError error;
    PolygonSoup soup;
};

inline Imported import_bytes(Importer importer, const ScratchDir& dir, const std::string& name,
                             const std::string& bytes) {
    Imported result;
    result.error = importer(dir.write(name, bytes), result.soup);
    return result;
}

// Polygon i as its list of position indices.
inline std::vector<std::vector<uint32_t>> polygons(const PolygonSoup& soup) {
    std::vector<std::vector<uint32_t>> all;
    for (size_t i = 0; i < soup.polygon_count(); ++i) {
        all.emplace_back(soup.corner_position.begin() + soup.face_offsets[i],
                         soup.corner_position.begin() + soup.face_offsets[i + 1]);
    }
    return all;
}

inline std::vector<std::vector<float>> coordinates(const std::vector<Vec3f>& points) {
    std::vector<std::vector<float>> all;
    for (const Vec3f& p : points) all.push_back({p.x, p.y, p.z});
    return all;
}

inline bool has_testdata() { return std::filesystem::is_directory(INKFIN_TESTDATA_DIR); }

inline std::string testdata(const std::string& relative) {
    return std::string(INKFIN_TESTDATA_DIR) + "/" + relative;
}

inline std::string read_all(const std::string& path) {
    std::string bytes;
    FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return bytes;
    char buffer[65536];
    size_t got;
    while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0) bytes.append(buffer, got);
    std::fclose(f);
    return bytes;
}

// UTF-8/ASCII text as UTF-16 with a byte-order mark.
inline std::string utf16(const std::string& ascii, bool big_endian) {
    std::string out = big_endian ? "\xFE\xFF" : "\xFF\xFE";
    for (char c : ascii) {
        if (big_endian) {
            out += '\0';
            out += c;
        } else {
            out += c;
            out += '\0';
        }
    }
    return out;
}

}  // namespace inkbake::testing

#define INKFIN_REQUIRE_TESTDATA()                                     \
    do {                                                              \
        if (!::inkbake::testing::has_testdata())                      \
            GTEST_SKIP() << "no testdata at " << INKFIN_TESTDATA_DIR; \
    } while (0)
