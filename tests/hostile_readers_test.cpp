// Hostile input against the bake library's readers and writers: the spec's level count used
// as a shift, files that are not regular files or are too large, KTX2 levels overlapping
// each other or the header, and FileSet's all-or-nothing commit.
#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/file_set.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/tam_spec.hpp"

#include "process_runner.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>

using namespace hatch::bake;
namespace fs = std::filesystem;

namespace {

Tam smallTam() {
    TamSpec spec;
    spec.toneCount = 2;
    spec.finestSize = 16;
    spec.levelCount = 2;
    Tam tam = makeEmptyTam(spec);
    for (size_t i = 0; i < tam.texels.size(); ++i)
        tam.texels[i] = uint8_t(i * 31);
    return tam;
}

void put64(std::vector<uint8_t>& b, size_t at, uint64_t v) {
    for (int i = 0; i < 8; ++i)
        b[at + size_t(i)] = uint8_t(v >> (8 * i));
}

uint64_t get64(const std::vector<uint8_t>& b, size_t at) {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
        v |= uint64_t(b[at + size_t(i)]) << (8 * i);
    return v;
}

constexpr size_t kLevelIndex = 80; ///< level m's entry at 80 + 24 m: offset, length, length

std::string textOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> namesIn(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

TEST(HostileSpec, LevelCountBeyond32IsAnErrorNotAShift) {
    for (uint32_t count : {33u, 40u, 64u, 1000u, 0xFFFFFFFFu}) {
        TamSpec spec;
        spec.levelCount = count;
        EXPECT_NE(validate(spec).find("level count " + std::to_string(count)), std::string::npos)
            << validate(spec);
    }
}

TEST(HostileReaders, FifoIsRefusedAtOnce) {
    const std::string fifo = hatch::test::scratchDir("hostile_read_fifo") + "/fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto start = std::chrono::steady_clock::now();
    auto bytes = readFile(fifo);
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.error().message.find("not a regular file"), std::string::npos);
    EXPECT_FALSE(regularFileSize(fifo, 100).ok());
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(HostileReaders, DevicesAndDirectoriesAreRefused) {
    for (const char* path : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
        auto bytes = readFile(path);
        ASSERT_FALSE(bytes.ok()) << path;
        EXPECT_NE(bytes.error().message.find("not a regular file"), std::string::npos);
    }
    EXPECT_FALSE(readFile("/").ok());
    EXPECT_FALSE(readKtx2("/dev/zero").ok());
}

TEST(HostileReaders, LargerThanTheCapIsRefusedBeforeReading) {
    const std::string path = hatch::test::scratchDir("hostile_read_cap") + "/big";
    hatch::test::writeText(path, std::string(1000, 'x'));
    auto bytes = readFile(path, 999);
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.error().message.find("more than the limit of 999"), std::string::npos)
        << bytes.error().message;
    EXPECT_TRUE(readFile(path, 1000).ok());
    EXPECT_FALSE(regularFileSize(path, 999).ok());
    EXPECT_EQ(*regularFileSize(path, 1000), 1000u);
}

TEST(HostileKtx2, LevelsOverlappingEachOtherOrTheHeaderAreRejected) {
    const std::vector<uint8_t> good = encodeKtx2(smallTam());
    ASSERT_TRUE(decodeKtx2(good).ok());
    const uint32_t levels = uint32_t(good[40]) | uint32_t(good[41]) << 8;
    ASSERT_GE(levels, 2u);

    // Level 1 placed at level 0's offset, inside it.
    std::vector<uint8_t> inside = good;
    put64(inside, kLevelIndex + 24, get64(good, kLevelIndex));
    auto a = decodeKtx2(inside);
    ASSERT_FALSE(a.ok());
    EXPECT_NE(a.error().message.find("overlaps"), std::string::npos) << a.error().message;

    // The smallest level moved onto the header (offset 0, 4-byte aligned).
    std::vector<uint8_t> header = good;
    put64(header, kLevelIndex + 24 * (levels - 1), 0);
    auto b = decodeKtx2(header);
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.error().message.find("overlaps"), std::string::npos) << b.error().message;
    EXPECT_NE(b.error().message.find("header"), std::string::npos) << b.error().message;
}

TEST(HostileKtx2, UncompressedLengthMismatchSaysWhichLength) {
    std::vector<uint8_t> bytes = encodeKtx2(smallTam());
    put64(bytes, kLevelIndex + 16, get64(bytes, kLevelIndex + 8) + 1);
    auto image = decodeKtx2(bytes);
    ASSERT_FALSE(image.ok());
    const std::string& message = image.error().message;
    EXPECT_NE(message.find("uncompressed length"), std::string::npos) << message;
    const std::string length = std::to_string(get64(bytes, kLevelIndex + 8));
    EXPECT_EQ(message.find(length + " bytes, expected " + length), std::string::npos) << message;
}

TEST(FileSet, CommitsEveryFileWithUnpredictableTemporaries) {
    const std::string dir = hatch::test::scratchDir("file_set_commit");
    FileSet set;
    ASSERT_TRUE(set.add(dir + "/new/a.txt", std::string_view("a")).ok());
    ASSERT_TRUE(set.add(dir + "/new/deeper/b.txt", std::string_view("b")).ok());
    EXPECT_FALSE(set.add(dir + "/new/a.txt", std::string_view("again")).ok());
    EXPECT_FALSE(fs::exists(dir + "/new")); // nothing before commit()
    ASSERT_TRUE(set.commit().ok());
    EXPECT_EQ(textOf(dir + "/new/a.txt"), "a");
    EXPECT_EQ(textOf(dir + "/new/deeper/b.txt"), "b");
    EXPECT_EQ(namesIn(dir + "/new"), (std::vector<std::string>{"a.txt", "deeper"}));
    struct stat st {};
    ASSERT_EQ(::stat((dir + "/new/a.txt").c_str(), &st), 0);
    EXPECT_NE(st.st_mode & 0044, 0u) << "the final mode follows the umask, not 0600";
}

TEST(FileSet, AFailureLeavesEveryEarlierFileAndNoNewFolder) {
    const std::string dir = hatch::test::scratchDir("file_set_failure");
    hatch::test::writeText(dir + "/a.txt", "old a");
    hatch::test::writeText(dir + "/file", "a file, not a folder");
    fs::create_directories(dir + "/c.txt/child"); // cannot be replaced by a file
    {
        FileSet set;
        ASSERT_TRUE(set.add(dir + "/a.txt", std::string_view("new a")).ok());
        ASSERT_TRUE(set.add(dir + "/fresh/b.txt", std::string_view("b")).ok());
        ASSERT_TRUE(set.add(dir + "/c.txt", std::string_view("c")).ok());
        auto committed = set.commit();
        ASSERT_FALSE(committed.ok());
        EXPECT_NE(committed.error().message.find("c.txt"), std::string::npos);
    }
    {
        FileSet set;
        ASSERT_TRUE(set.add(dir + "/a.txt", std::string_view("new a")).ok());
        ASSERT_TRUE(set.add(dir + "/file/b.txt", std::string_view("b")).ok());
        EXPECT_FALSE(set.commit().ok());
    }
    EXPECT_EQ(textOf(dir + "/a.txt"), "old a");
    EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"a.txt", "c.txt", "file"}));
}

TEST(FileSet, NamesBeyondNameMaxAreErrorsBeforeWriting) {
    const std::string dir = hatch::test::scratchDir("file_set_name_max");
    FileSet set;
    ASSERT_TRUE(set.add(dir + "/ok.txt", std::string_view("x")).ok());
    ASSERT_TRUE(set.add(dir + "/" + std::string(256, 'n'), std::string_view("y")).ok());
    auto committed = set.commit();
    ASSERT_FALSE(committed.ok());
    EXPECT_NE(committed.error().message.find("longer than"), std::string::npos);
    EXPECT_TRUE(namesIn(dir).empty());
}
