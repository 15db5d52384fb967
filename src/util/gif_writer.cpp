// SPDX-License-Identifier: MIT
#include "util/gif_writer.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <unordered_map>
#include <utility>

namespace sgl {

namespace detail {

namespace {

/// Packs LZW codes least significant bit first, as GIF stores them (spec appendix F).
class BitPacker {
  public:
    explicit BitPacker(std::vector<uint8_t>& out) : out_(out) {}

    void put(uint32_t code, int bits) {
        acc_ |= uint64_t(code) << count_;
        count_ += bits;
        while (count_ >= 8) {
            out_.push_back(uint8_t(acc_ & 0xFF));
            acc_ >>= 8;
            count_ -= 8;
        }
    }
    /// Writes out a last partial byte (zero padded).
    void flush() {
        if (count_ > 0) out_.push_back(uint8_t(acc_ & 0xFF));
        acc_ = 0;
        count_ = 0;
    }

  private:
    std::vector<uint8_t>& out_;
    uint64_t acc_ = 0;
    int count_ = 0;
};

/// The encoder's string table: (prefix code, next index) -> code, open addressing. At most
/// 4096 - 258 strings live in it between clears, so 8192 slots keep it under half full.
class StringTable {
  public:
    static constexpr int Slots = 8192;

    StringTable() { clear(); }
    void clear() { keys_.fill(Empty); }

    /// The code of `prefix` followed by `index`, or -1.
    int find(int prefix, int index) const {
        const uint32_t key = makeKey(prefix, index);
        for (uint32_t s = slotOf(key);; s = (s + 1) & (Slots - 1)) {
            if (keys_[s] == Empty) return -1;
            if (keys_[s] == key) return codes_[s];
        }
    }
    void insert(int prefix, int index, int code) {
        const uint32_t key = makeKey(prefix, index);
        uint32_t s = slotOf(key);
        while (keys_[s] != Empty) s = (s + 1) & (Slots - 1);
        keys_[s] = key;
        codes_[s] = int16_t(code);
    }

  private:
    static constexpr uint32_t Empty = 0xFFFFFFFFu;
    static uint32_t makeKey(int prefix, int index) {
        return uint32_t(prefix) << 8 | uint32_t(index);
    }
    // Fibonacci hashing: the top 13 bits of key * 2^32 / phi.
    static uint32_t slotOf(uint32_t key) { return (key * 2654435769u) >> (32 - 13); }

    std::array<uint32_t, Slots> keys_;
    std::array<int16_t, Slots> codes_;
};

}  // namespace

std::vector<uint8_t> lzwCompress(const std::vector<uint8_t>& indices, int minCodeSize) {
    CHECK(minCodeSize >= 2 && minCodeSize <= 8);
    // Codes 0 .. 2^min - 1 are the indices themselves, then Clear and End of Information;
    // new strings take the codes after those, up to 4095 (12 bits).
    const int clearCode = 1 << minCodeSize;
    const int endCode = clearCode + 1;
    constexpr int MaxCode = 4095;

    std::vector<uint8_t> out;
    out.reserve(indices.size() / 2 + 16);
    BitPacker bits(out);
    StringTable table;
    int codeSize = minCodeSize + 1;
    int nextCode = endCode + 1;
    const auto reset = [&] {
        table.clear();
        codeSize = minCodeSize + 1;
        nextCode = endCode + 1;
    };
    // Writes a code of the data stream. The decoder adds a string for every code after the
    // first one past a Clear, so after reading this code it has nextCode strings, and it
    // widens its codes when that count reaches 2^codeSize: widen in step with it.
    const auto emit = [&](int code) {
        bits.put(uint32_t(code), codeSize);
        if (nextCode == (1 << codeSize) && codeSize < 12) ++codeSize;
    };

    // A Clear first, as decoders expect.
    bits.put(uint32_t(clearCode), codeSize);
    if (!indices.empty()) {
        int prefix = indices[0];
        CHECK_LT(prefix, clearCode);
        for (size_t i = 1; i < indices.size(); ++i) {
            const int index = indices[i];
            CHECK_LT(index, clearCode);
            if (const int code = table.find(prefix, index); code >= 0) {
                prefix = code;  // the string goes on
                continue;
            }
            emit(prefix);
            if (nextCode <= MaxCode) {
                table.insert(prefix, index, nextCode++);
            } else {
                // The table is full: start again (the decoder resets on Clear too).
                bits.put(uint32_t(clearCode), codeSize);
                reset();
            }
            prefix = index;
        }
        emit(prefix);
    }
    bits.put(uint32_t(endCode), codeSize);
    bits.flush();
    return out;
}

namespace {

/// One distinct colour of an image and how many pixels have it.
struct ColorCount {
    std::array<uint8_t, 3> rgb;
    uint32_t count;
};

uint32_t packRgb(const uint8_t* p) { return uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2]; }

/// A box of median cut: a range of the colour list.
struct Box {
    size_t begin, end;
    int axis = 0;    ///< the channel with the largest spread
    int spread = 0;  ///< max - min on that channel
    uint64_t pixels = 0;
};

Box measure(const std::vector<ColorCount>& colors, size_t begin, size_t end) {
    Box box{begin, end};
    std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
    for (size_t i = begin; i < end; ++i) {
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], int(colors[i].rgb[c]));
            hi[c] = std::max(hi[c], int(colors[i].rgb[c]));
        }
        box.pixels += colors[i].count;
    }
    for (int c = 0; c < 3; ++c) {
        if (hi[c] - lo[c] > box.spread) {
            box.spread = hi[c] - lo[c];
            box.axis = c;
        }
    }
    return box;
}

}  // namespace

Quantized quantizeMedianCut(const Image& image) {
    constexpr size_t MaxColors = 256;
    const size_t pixelCount = size_t(image.width) * size_t(image.height);

    // Count the distinct colours.
    std::unordered_map<uint32_t, uint32_t> histogram;
    histogram.reserve(std::min<size_t>(pixelCount, 1 << 16));
    for (size_t i = 0; i < pixelCount; ++i) ++histogram[packRgb(&image.rgba[i * 4])];
    std::vector<ColorCount> colors;
    colors.reserve(histogram.size());
    for (const auto& [rgb, count] : histogram)
        colors.push_back({{uint8_t(rgb >> 16), uint8_t(rgb >> 8), uint8_t(rgb)}, count});
    // A fixed order, so the output does not depend on the hash map's.
    std::sort(colors.begin(), colors.end(),
              [](const ColorCount& a, const ColorCount& b) { return a.rgb < b.rgb; });

    // Median cut (Heckbert 1982): split the box with the widest channel spread at the
    // pixel-weighted median of that channel until there are 256 boxes or none can be split.
    // With 256 colours or fewer every colour gets a box of its own, so the palette is exact.
    std::vector<Box> boxes;
    if (!colors.empty()) boxes.push_back(measure(colors, 0, colors.size()));
    while (boxes.size() < MaxColors) {
        size_t pick = boxes.size();
        for (size_t b = 0; b < boxes.size(); ++b) {
            if (boxes[b].end - boxes[b].begin < 2) continue;
            if (pick == boxes.size() || boxes[b].spread > boxes[pick].spread ||
                (boxes[b].spread == boxes[pick].spread && boxes[b].pixels > boxes[pick].pixels))
                pick = b;
        }
        if (pick == boxes.size()) break;  // every box holds one colour
        const Box box = boxes[pick];
        const auto first = colors.begin() + ptrdiff_t(box.begin);
        const auto last = colors.begin() + ptrdiff_t(box.end);
        std::sort(first, last, [axis = box.axis](const ColorCount& a, const ColorCount& b) {
            return a.rgb[axis] != b.rgb[axis] ? a.rgb[axis] < b.rgb[axis] : a.rgb < b.rgb;
        });
        // The first colour where half of the box's pixels lie before it; both halves
        // keep at least one colour.
        uint64_t seen = 0;
        size_t split = box.begin + 1;
        for (size_t i = box.begin; i + 1 < box.end; ++i) {
            seen += colors[i].count;
            split = i + 1;
            if (2 * seen >= box.pixels) break;
        }
        boxes[pick] = measure(colors, box.begin, split);
        boxes.push_back(measure(colors, split, box.end));
    }

    // Each box's colour is the pixel-weighted mean of its colours.
    Quantized q;
    q.paletteRgb.reserve(boxes.size() * 3);
    for (const Box& box : boxes) {
        std::array<uint64_t, 3> sum{0, 0, 0};
        for (size_t i = box.begin; i < box.end; ++i)
            for (int c = 0; c < 3; ++c) sum[c] += uint64_t(colors[i].rgb[c]) * colors[i].count;
        for (int c = 0; c < 3; ++c)
            q.paletteRgb.push_back(uint8_t((sum[c] + box.pixels / 2) / box.pixels));
    }

    // Map each distinct colour to its nearest palette entry (squared RGB distance), then
    // each pixel through that map.
    const size_t paletteSize = boxes.size();
    for (auto& [rgb, slot] : histogram) {
        const int r = int(rgb >> 16), g = int((rgb >> 8) & 0xFF), b = int(rgb & 0xFF);
        int best = 0, bestDistance = 1 << 30;
        for (size_t k = 0; k < paletteSize; ++k) {
            const int dr = r - q.paletteRgb[k * 3], dg = g - q.paletteRgb[k * 3 + 1],
                      db = b - q.paletteRgb[k * 3 + 2];
            const int d = dr * dr + dg * dg + db * db;
            if (d < bestDistance) {
                bestDistance = d;
                best = int(k);
            }
        }
        slot = uint32_t(best);  // the histogram's count is no longer needed
    }
    q.indices.resize(pixelCount);
    for (size_t i = 0; i < pixelCount; ++i)
        q.indices[i] = uint8_t(histogram.find(packRgb(&image.rgba[i * 4]))->second);
    return q;
}

}  // namespace detail

namespace {

void putU16(std::vector<uint8_t>& out, int v) {
    out.push_back(uint8_t(v & 0xFF));
    out.push_back(uint8_t((v >> 8) & 0xFF));
}

void putBytes(std::vector<uint8_t>& out, const char* s) {
    out.insert(out.end(), s, s + std::strlen(s));
}

}  // namespace

GifEncoder::GifEncoder(int width, int height, GifOptions options) : width_(width), height_(height) {
    CHECK(width >= 1 && width <= MaxGifSide);
    CHECK(height >= 1 && height <= MaxGifSide);
    CHECK_GE(options.loopCount, -1);
    CHECK_LE(options.loopCount, 65535);

    // Header and logical screen descriptor (spec §17-18): no global colour table (each
    // frame brings its own), colour resolution 8 bits, pixel aspect ratio unspecified.
    putBytes(bytes_, "GIF89a");
    putU16(bytes_, width);
    putU16(bytes_, height);
    bytes_.push_back(0x70);  // no global table | colour resolution (8 - 1) << 4
    bytes_.push_back(0);     // background colour index
    bytes_.push_back(0);     // aspect ratio

    // NETSCAPE2.0 application extension: sub-block 1 holds the loop count.
    if (options.loopCount >= 0) {
        bytes_.push_back(0x21);
        bytes_.push_back(0xFF);
        bytes_.push_back(11);
        putBytes(bytes_, "NETSCAPE2.0");
        bytes_.push_back(3);
        bytes_.push_back(1);
        putU16(bytes_, options.loopCount);
        bytes_.push_back(0);
    }
}

void GifEncoder::addFrame(const Image& frame, int delayCentiseconds) {
    CHECK(!finished_);
    CHECK_EQ(frame.width, width_);
    CHECK_EQ(frame.height, height_);
    CHECK(delayCentiseconds >= 0 && delayCentiseconds <= MaxGifDelay);

    // Graphic control extension (spec §23): disposal 1 (leave the frame in place; every
    // frame covers the whole screen anyway), no transparency, the delay.
    bytes_.push_back(0x21);
    bytes_.push_back(0xF9);
    bytes_.push_back(4);
    bytes_.push_back(1 << 2);
    putU16(bytes_, delayCentiseconds);
    bytes_.push_back(0);  // transparent colour index (unused)
    bytes_.push_back(0);

    // Image descriptor (spec §20) with a 256-entry local colour table (spec §21).
    const detail::Quantized q = detail::quantizeMedianCut(frame);
    bytes_.push_back(0x2C);
    putU16(bytes_, 0);
    putU16(bytes_, 0);
    putU16(bytes_, width_);
    putU16(bytes_, height_);
    bytes_.push_back(0x80 | 7);  // local table of 2^(7+1) entries, not interlaced
    bytes_.insert(bytes_.end(), q.paletteRgb.begin(), q.paletteRgb.end());
    bytes_.resize(bytes_.size() + (768 - q.paletteRgb.size()), 0);  // unused entries black

    // Table based image data (spec §22): LZW minimum code size, then the codes in
    // sub-blocks of at most 255 bytes, then an empty block.
    constexpr int MinCodeSize = 8;
    bytes_.push_back(MinCodeSize);
    const std::vector<uint8_t> data = detail::lzwCompress(q.indices, MinCodeSize);
    for (size_t at = 0; at < data.size(); at += 255) {
        const size_t n = std::min<size_t>(255, data.size() - at);
        bytes_.push_back(uint8_t(n));
        bytes_.insert(bytes_.end(), data.begin() + ptrdiff_t(at), data.begin() + ptrdiff_t(at + n));
    }
    bytes_.push_back(0);
    ++frames_;
}

void GifEncoder::finish() {
    CHECK(!finished_);
    CHECK_GT(frames_, 0);
    bytes_.push_back(0x3B);  // trailer
    finished_ = true;
}

std::vector<uint8_t> GifEncoder::takeBytes() {
    std::vector<uint8_t> out;
    out.swap(bytes_);
    return out;
}

GifWriter::GifWriter(std::string path, std::ofstream file, GifEncoder encoder)
    : path_(std::move(path)), file_(std::move(file)), encoder_(std::move(encoder)) {}

Result<GifWriter> GifWriter::create(const std::string& path, int width, int height,
                                    GifOptions options) {
    if (width < 1 || width > MaxGifSide || height < 1 || height > MaxGifSide)
        return Error(FileLoc{path}, "a GIF is 1..65535 pixels on each side");
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    if (!file) return Error(FileLoc{path}, "cannot open for writing");
    GifWriter writer(path, std::move(file), GifEncoder(width, height, options));
    if (Status s = writer.flush(); !s) return s.error();
    return writer;
}

Status GifWriter::flush() {
    const std::vector<uint8_t> bytes = encoder_.takeBytes();
    file_.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!file_) return Error(FileLoc{path_}, "write failed");
    return Ok{};
}

Status GifWriter::addFrame(const Image& frame, int delayCentiseconds) {
    if (frame.width != encoder_.width() || frame.height != encoder_.height())
        return Error(FileLoc{path_}, "a frame's size differs from the animation's");
    if (delayCentiseconds < 0 || delayCentiseconds > MaxGifDelay)
        return Error(FileLoc{path_}, "frame delay outside 0..65535 centiseconds");
    encoder_.addFrame(frame, delayCentiseconds);
    return flush();
}

Status GifWriter::close() {
    if (encoder_.frameCount() == 0) return Error(FileLoc{path_}, "an animation needs a frame");
    encoder_.finish();
    if (Status s = flush(); !s) return s;
    file_.close();
    if (!file_) return Error(FileLoc{path_}, "write failed");
    return Ok{};
}

}  // namespace sgl
