// SPDX-License-Identifier: MIT
// GIF encoder tests: frames encoded by GifEncoder are decoded again by stb_image (an
// independent decoder) and compared with the input, exactly where a frame has at most 256
// colours and within the quantisation error otherwise; LZW edge cases (table resets at 4096
// codes, code width changes, tiny and uniform inputs) go through the same round trip.
#include "util/gif_writer.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace sgl {
namespace {

/// A decoded animation: frames as RGBA images and their delays in milliseconds.
struct Decoded {
    std::vector<Image> frames;
    std::vector<int> delaysMs;
};

/// Decodes with stb_image; fails the test when it refuses.
Decoded decode(const std::vector<uint8_t>& bytes) {
    Decoded d;
    int* delays = nullptr;
    int w = 0, h = 0, n = 0, comp = 0;
    stbi_uc* data =
        stbi_load_gif_from_memory(bytes.data(), int(bytes.size()), &delays, &w, &h, &n, &comp, 4);
    if (!data) {
        ADD_FAILURE() << "stb_image: " << stbi_failure_reason();
        return d;
    }
    const size_t frameBytes = size_t(w) * size_t(h) * 4;
    for (int i = 0; i < n; ++i) {
        Image f(w, h);
        std::copy(data + frameBytes * size_t(i), data + frameBytes * size_t(i + 1), f.rgba.begin());
        d.frames.push_back(std::move(f));
        d.delaysMs.push_back(delays ? delays[i] : -1);
    }
    stbi_image_free(data);
    stbi_image_free(delays);
    return d;
}

std::vector<uint8_t> encode(const std::vector<Image>& frames, int delayCs = 10,
                            GifOptions options = {}) {
    GifEncoder enc(frames.at(0).width, frames.at(0).height, options);
    for (const Image& f : frames) enc.addFrame(f, delayCs);
    enc.finish();
    return enc.takeBytes();
}

/// The largest channel difference (RGB; alpha must be 255 in the decoded image).
int maxDifference(const Image& a, const Image& decoded) {
    int d = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(a.rgba[i + c]) - int(decoded.rgba[i + c])));
        if (decoded.rgba[i + 3] != 255) return 1000;
    }
    return d;
}

Image solid(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
    Image img(w, h);
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        img.rgba[i] = r;
        img.rgba[i + 1] = g;
        img.rgba[i + 2] = b;
        img.rgba[i + 3] = 255;
    }
    return img;
}

/// Random pixels drawn from `colors` distinct colours (seeded).
Image randomPalette(int w, int h, int colors, uint32_t seed) {
    std::mt19937 rng(seed);
    std::vector<std::array<uint8_t, 3>> table;
    for (int i = 0; i < colors; ++i)
        table.push_back({uint8_t(i * 37 + 11), uint8_t(i * 91 + 5), uint8_t(255 - i)});
    Image img(w, h);
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        const auto& c = table[rng() % table.size()];
        img.rgba[i] = c[0];
        img.rgba[i + 1] = c[1];
        img.rgba[i + 2] = c[2];
        img.rgba[i + 3] = 255;
    }
    return img;
}

TEST(GifEncoder, OnePixelRoundTrips) {
    const Decoded d = decode(encode({solid(1, 1, 200, 100, 50)}));
    ASSERT_EQ(d.frames.size(), 1u);
    EXPECT_EQ(maxDifference(solid(1, 1, 200, 100, 50), d.frames[0]), 0);
}

TEST(GifEncoder, HeaderAndLoopExtension) {
    const std::vector<uint8_t> bytes = encode({solid(3, 2, 0, 0, 0)});
    ASSERT_GT(bytes.size(), 32u);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 6), "GIF89a");
    EXPECT_EQ(bytes[6], 3);  // width, little endian
    EXPECT_EQ(bytes[8], 2);
    EXPECT_EQ(bytes.back(), 0x3B);
    const std::string s(bytes.begin(), bytes.end());
    EXPECT_NE(s.find("NETSCAPE2.0"), std::string::npos);

    GifOptions once;
    once.loopCount = -1;
    const std::vector<uint8_t> noLoop = encode({solid(3, 2, 0, 0, 0)}, 10, once);
    EXPECT_EQ(std::string(noLoop.begin(), noLoop.end()).find("NETSCAPE2.0"), std::string::npos);
    EXPECT_EQ(decode(noLoop).frames.size(), 1u);
}

// At most 256 colours: every colour gets its own palette entry, so the round trip is exact.
TEST(GifEncoder, FramesWithFewColorsAreExact) {
    for (int colors : {1, 2, 3, 17, 255, 256}) {
        const Image img = randomPalette(40, 30, colors, uint32_t(colors));
        const Decoded d = decode(encode({img}));
        ASSERT_EQ(d.frames.size(), 1u) << colors;
        EXPECT_EQ(maxDifference(img, d.frames[0]), 0) << colors << " colours";
    }
}

// Several frames of different content keep their order, pixels and delays.
TEST(GifEncoder, AnimationFramesAndDelays) {
    std::vector<Image> frames;
    for (int i = 0; i < 5; ++i)
        frames.push_back(randomPalette(17, 9, 5 + i * 40, uint32_t(100 + i)));
    const Decoded d = decode(encode(frames, 7));
    ASSERT_EQ(d.frames.size(), frames.size());
    for (size_t i = 0; i < frames.size(); ++i) {
        EXPECT_EQ(maxDifference(frames[i], d.frames[i]), 0) << "frame " << i;
        EXPECT_EQ(d.delaysMs[i], 70) << "frame " << i;
    }
}

// Smooth gradients with far more than 256 colours: median cut keeps the error small.
TEST(GifEncoder, ManyColorsWithinQuantisationError) {
    Image img(128, 96);
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            uint8_t* p = img.pixel(x, y);
            p[0] = uint8_t(x * 2);
            p[1] = uint8_t(y * 255 / 95);
            p[2] = uint8_t((x + y) / 2);
            p[3] = 255;
        }
    }
    const Decoded d = decode(encode({img}));
    ASSERT_EQ(d.frames.size(), 1u);
    // 128 x 96 levels in a 3-D cube split into 256 boxes: each box spans at most ~16 levels
    // per channel, so the nearest entry is within about half of that.
    EXPECT_LE(maxDifference(img, d.frames[0]), 16);
    // And on average much closer.
    double sum = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c)
            sum += std::abs(int(img.rgba[i + c]) - int(d.frames[0].rgba[i + c]));
    EXPECT_LT(sum / double(img.width * img.height * 3), 4.0);
}

// Random indices fill the LZW table quickly: a 300 x 200 frame of 256 random colours forces
// several resets at 4096 codes and every code width from 9 to 12 bits.
TEST(GifEncoder, LzwTableResetsRoundTrip) {
    const Image img = randomPalette(300, 200, 256, 7);
    const Decoded d = decode(encode({img}));
    ASSERT_EQ(d.frames.size(), 1u);
    EXPECT_EQ(maxDifference(img, d.frames[0]), 0);
}

// The decoder widens its codes after the last data code too, before reading End of
// Information; lengths on both sides of each width change (and of the first reset) must
// all decode.
TEST(GifEncoder, EveryLengthAroundCodeWidthChanges) {
    const Image source = randomPalette(4200, 1, 256, 11);
    for (int n = 1; n <= 4200; n += (n < 300 || (n > 3700 && n < 4200)) ? 1 : 7) {
        Image img(n, 1);
        std::copy(source.rgba.begin(), source.rgba.begin() + n * 4, img.rgba.begin());
        const Decoded d = decode(encode({img}));
        ASSERT_EQ(d.frames.size(), 1u) << "length " << n;
        ASSERT_EQ(maxDifference(img, d.frames[0]), 0) << "length " << n;
    }
}

// A uniform frame compresses into long strings (the KwKwK case of LZW on every step).
TEST(GifEncoder, UniformFrameCompresses) {
    const Image img = solid(200, 200, 10, 20, 30);
    const std::vector<uint8_t> bytes = encode({img});
    EXPECT_LT(bytes.size(), 2000u);  // 40000 pixels
    const Decoded d = decode(bytes);
    ASSERT_EQ(d.frames.size(), 1u);
    EXPECT_EQ(maxDifference(img, d.frames[0]), 0);
}

// Small minimum code sizes go through the same code path; decode the raw LZW stream by
// wrapping it in a GIF by hand with a 4-colour global table.
TEST(GifLzw, SmallMinimumCodeSize) {
    std::mt19937 rng(3);
    std::vector<uint8_t> indices(64 * 50);
    for (uint8_t& i : indices) i = uint8_t(rng() % 4);
    const std::vector<uint8_t> lzw = detail::lzwCompress(indices, 2);
    std::vector<uint8_t> gif = {'G', 'I', 'F', '8', '9', 'a', 64, 0, 50, 0, 0xF1, 0, 0};
    const uint8_t palette[12] = {0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255};
    gif.insert(gif.end(), palette, palette + 12);
    const uint8_t descriptor[10] = {0x2C, 0, 0, 0, 0, 64, 0, 50, 0, 0};
    gif.insert(gif.end(), descriptor, descriptor + 10);
    gif.push_back(2);
    for (size_t at = 0; at < lzw.size(); at += 255) {
        const size_t n = std::min<size_t>(255, lzw.size() - at);
        gif.push_back(uint8_t(n));
        gif.insert(gif.end(), lzw.begin() + ptrdiff_t(at), lzw.begin() + ptrdiff_t(at + n));
    }
    gif.push_back(0);
    gif.push_back(0x3B);
    const Decoded d = decode(gif);
    ASSERT_EQ(d.frames.size(), 1u);
    for (size_t i = 0; i < indices.size(); ++i) {
        const uint8_t* p = &d.frames[0].rgba[i * 4];
        ASSERT_EQ(p[0], palette[indices[i] * 3]) << i;
        ASSERT_EQ(p[1], palette[indices[i] * 3 + 1]) << i;
        ASSERT_EQ(p[2], palette[indices[i] * 3 + 2]) << i;
    }
}

TEST(GifQuantize, FewColorsMapExactly) {
    const Image img = randomPalette(10, 10, 3, 1);
    const detail::Quantized q = detail::quantizeMedianCut(img);
    EXPECT_EQ(q.paletteRgb.size(), 9u);
    ASSERT_EQ(q.indices.size(), 100u);
    for (size_t i = 0; i < q.indices.size(); ++i)
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(q.paletteRgb[q.indices[i] * 3 + c], img.rgba[i * 4 + c]);
}

TEST(GifWriter, StreamsToAFile) {
    const std::string path =
        (std::filesystem::temp_directory_path() / "softgl_gif_writer_test.gif").string();
    Result<GifWriter> w = GifWriter::create(path, 8, 4);
    ASSERT_TRUE(w.ok()) << w.error().toString();
    EXPECT_FALSE(w->addFrame(solid(4, 4, 0, 0, 0), 5).ok());  // wrong size
    for (int i = 0; i < 3; ++i)
        ASSERT_TRUE(w->addFrame(solid(8, 4, uint8_t(i * 80), 0, 0), 5).ok());
    ASSERT_TRUE(w->close().ok());
    std::ifstream f(path, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                     std::istreambuf_iterator<char>());
    const Decoded d = decode(bytes);
    ASSERT_EQ(d.frames.size(), 3u);
    EXPECT_EQ(d.frames[2].rgba[0], 160);
    std::filesystem::remove(path);
}

TEST(GifWriter, ErrorsNameThePath) {
    Result<GifWriter> w = GifWriter::create("/no/such/folder/x.gif", 8, 4);
    ASSERT_FALSE(w.ok());
    EXPECT_NE(w.error().toString().find("/no/such/folder/x.gif"), std::string::npos);

    const std::string path =
        (std::filesystem::temp_directory_path() / "softgl_gif_writer_empty.gif").string();
    Result<GifWriter> empty = GifWriter::create(path, 2, 2);
    ASSERT_TRUE(empty.ok());
    EXPECT_FALSE(empty->close().ok());  // no frames
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace sgl
