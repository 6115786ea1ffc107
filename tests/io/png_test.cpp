// PNG output: exact round trip, and atomic writes that leave no file behind on failure.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "support/temp_dir.h"
#include "vol/base/error.h"
#include "vol/io/png.h"

namespace {

vol::RgbaImage pattern(int w, int h) {
    vol::RgbaImage img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.at(x, y);
            p[0] = static_cast<std::uint8_t>(x * 37 + y);
            p[1] = static_cast<std::uint8_t>(y * 53 + 7);
            p[2] = static_cast<std::uint8_t>((x ^ y) * 11);
            p[3] = static_cast<std::uint8_t>((x + y) % 3 == 0 ? 255 : (x * 19 + y * 5) % 256);
        }
    return img;
}

std::size_t entries(const std::filesystem::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
}

}  // namespace

TEST(Png, WriteReadRoundTrip) {
    vol::test::TempDir dir;
    for (auto [w, h] : {std::pair{7, 5}, std::pair{1, 1}, std::pair{64, 3}}) {
        const vol::RgbaImage img = pattern(w, h);
        const auto path = dir.file("img" + std::to_string(w) + ".png");
        vol::writePng(path, img);
        const vol::RgbaImage back = vol::readPng(path);
        EXPECT_EQ(back.width, w);
        EXPECT_EQ(back.height, h);
        EXPECT_EQ(back.pixels, img.pixels) << w << "x" << h;
    }
    EXPECT_EQ(entries(dir.path()), 3u);  // no temporaries left beside them
}

TEST(Png, FileStartsWithThePngSignature) {
    vol::test::TempDir dir;
    const auto path = dir.file("sig.png");
    vol::writePng(path, pattern(2, 2));
    std::FILE* f = std::fopen(path.c_str(), "rb");
    ASSERT_NE(f, nullptr);
    unsigned char sig[8] = {};
    EXPECT_EQ(std::fread(sig, 1, 8, f), 8u);
    std::fclose(f);
    const unsigned char expected[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    EXPECT_EQ(0, std::memcmp(sig, expected, 8));
}

TEST(Png, WriteIntoMissingDirectoryThrowsAndLeavesNoFile) {
    vol::test::TempDir dir;
    const auto path = dir.path() / "missing" / "out.png";
    EXPECT_THROW(vol::writePng(path, pattern(4, 4)), vol::InputError);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "missing"));
    EXPECT_EQ(entries(dir.path()), 0u);
}

TEST(Png, OverwriteReplacesTheFile) {
    vol::test::TempDir dir;
    const auto path = dir.file("o.png");
    vol::writePng(path, pattern(3, 3));
    const vol::RgbaImage second = pattern(5, 2);
    vol::writePng(path, second);
    EXPECT_EQ(vol::readPng(path).pixels, second.pixels);
    EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(Png, ReadErrors) {
    vol::test::TempDir dir;
    EXPECT_THROW((void)vol::readPng(dir.file("absent.png")), vol::InputError);
    const auto notPng = dir.write("fake.png", "this is not a PNG file at all");
    try {
        (void)vol::readPng(notPng);
        FAIL() << "expected InputError";
    } catch (const vol::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(notPng.string()), std::string::npos) << e.what();
    }
}
