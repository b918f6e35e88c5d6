// MappedFile against files that change under it: truncated (under the programs' SIGBUS guard,
// support/truncation_guard.h), rewritten in place, and replaced by rename (what inkbake does, and
// what must keep working).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "emesh.h"
#include "truncation_guard.h"

namespace {

constexpr size_t kPage = 4096;

std::string write_pages(const std::string& name, size_t pages) {
    const std::string path = ::testing::TempDir() + "/" + name;
    std::vector<char> bytes(pages * kPage);
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(1 + i % 251);  // never zero
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
    // An old modification time, so that a rewrite a moment after mapping always changes it
    // (the kernel's clock is coarse enough for two writes to share a timestamp otherwise).
    const struct timespec old_times[2] = {{946684800, 0}, {946684800, 0}};
    EXPECT_EQ(utimensat(AT_FDCWD, path.c_str(), old_times, 0), 0);
    return path;
}

uint64_t sum_bytes(const emesh::MappedFile& file) {
    uint64_t sum = 0;
    for (size_t i = 0; i < file.size(); ++i) sum += file.data()[i];
    return sum;
}

TEST(MappedFile, AnUnchangedFilePassesTheCheck) {
    emesh::install_truncation_guard();
    const std::string path = write_pages("unchanged.bin", 3);
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(path));
    EXPECT_GT(sum_bytes(file), 0u);
    EXPECT_FALSE(file.check_unchanged()) << file.check_unchanged().message;
    std::remove(path.c_str());
}

TEST(MappedFile, TruncationUnderTheMapReadsZerosAndIsReported) {
    emesh::install_truncation_guard();
    const std::string path = write_pages("truncated.bin", 8);
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(path));
    ASSERT_EQ(truncate(path.c_str(), off_t(kPage + 10)), 0);
    // Pages wholly past the new end would raise SIGBUS; the guard maps zeros over them.
    uint64_t tail = 0;
    for (size_t i = 2 * kPage; i < file.size(); ++i) tail += file.data()[i];
    EXPECT_EQ(tail, 0u);
    EXPECT_EQ(file.data()[0], 1);  // the first page is still the file's
    const emesh::Error error = file.check_unchanged();
    EXPECT_EQ(error.code, emesh::ErrorCode::io);
    EXPECT_NE(error.message.find("truncated below its 32768 mapped bytes"), std::string::npos) << error.message;
    std::remove(path.c_str());
}

TEST(MappedFile, TruncationNotTouchedByAReadIsStillReported) {
    const std::string path = write_pages("shrunk.bin", 4);
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(path));
    ASSERT_EQ(truncate(path.c_str(), off_t(100)), 0);
    const emesh::Error error = file.check_unchanged();
    EXPECT_EQ(error.code, emesh::ErrorCode::io);
    EXPECT_NE(error.message.find("100 bytes now, 16384 when mapped"), std::string::npos) << error.message;
    std::remove(path.c_str());
}

TEST(MappedFile, RewritingInPlaceIsReported) {
    const std::string path = write_pages("rewritten.bin", 2);
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(path));
    {
        std::fstream out(path, std::ios::binary | std::ios::in | std::ios::out);
        out.seekp(5000);
        out.put('x');
    }
    const emesh::Error error = file.check_unchanged();
    EXPECT_EQ(error.code, emesh::ErrorCode::io);
    EXPECT_NE(error.message.find("rewritten in place"), std::string::npos) << error.message;
    std::remove(path.c_str());
}

TEST(MappedFile, ReplacingByRenameLeavesTheMapOnTheOldBytes) {
    const std::string path = write_pages("replaced.bin", 2);
    emesh::MappedFile file;
    ASSERT_FALSE(file.map(path));
    const uint64_t before = sum_bytes(file);
    const std::string next = write_pages("replacement.bin", 1);
    ASSERT_EQ(std::rename(next.c_str(), path.c_str()), 0);
    EXPECT_EQ(sum_bytes(file), before);
    EXPECT_FALSE(file.check_unchanged()) << file.check_unchanged().message;
    std::remove(path.c_str());
}

TEST(MappedFile, AMovedMappingKeepsItsGuard) {
    emesh::install_truncation_guard();
    const std::string path = write_pages("moved.bin", 4);
    emesh::MappedFile first;
    ASSERT_FALSE(first.map(path));
    emesh::MappedFile second = std::move(first);
    EXPECT_EQ(first.data(), nullptr);
    ASSERT_EQ(truncate(path.c_str(), 0), 0);
    EXPECT_EQ(sum_bytes(second), 0u);
    EXPECT_EQ(second.check_unchanged().code, emesh::ErrorCode::io);
    std::remove(path.c_str());
}

}  // namespace
