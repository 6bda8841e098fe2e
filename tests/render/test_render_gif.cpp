#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "umirope_render/gif.hpp"

// stb_image's GIF loader is the independent decoder (its implementation comes from Debian's
// libstb, linked through umirope_render).
#include <stb/stb_image.h>

using namespace umirope::render;

namespace {

// A tiny GIF-flavoured LZW decoder written from the format's description, to check
// lzwCompress without trusting it.
std::vector<std::uint8_t> lzwDecode(const std::vector<std::uint8_t>& data, int minCodeSize) {
    const int clear = 1 << minCodeSize;
    const int end = clear + 1;
    std::vector<std::vector<std::uint8_t>> table;
    auto reset = [&] {
        table.clear();
        for (int i = 0; i < clear + 2; ++i) table.push_back({static_cast<std::uint8_t>(i)});
    };
    reset();
    int width = minCodeSize + 1;
    std::size_t bitPos = 0;
    auto read = [&](int bits) -> int {
        int v = 0;
        for (int i = 0; i < bits; ++i, ++bitPos) {
            if (bitPos / 8 >= data.size()) return -1;
            v |= ((data[bitPos / 8] >> (bitPos % 8)) & 1) << i;
        }
        return v;
    };
    std::vector<std::uint8_t> out;
    int previous = -1;
    for (;;) {
        const int code = read(width);
        if (code < 0) break;
        if (code == clear) {
            reset();
            width = minCodeSize + 1;
            previous = -1;
            continue;
        }
        if (code == end) break;
        std::vector<std::uint8_t> entry;
        if (code < static_cast<int>(table.size())) {
            entry = table[static_cast<std::size_t>(code)];
        } else if (code == static_cast<int>(table.size()) && previous >= 0) {
            entry = table[static_cast<std::size_t>(previous)];
            entry.push_back(entry[0]);
        } else {
            ADD_FAILURE() << "code " << code << " is not in the table of " << table.size();
            return out;
        }
        out.insert(out.end(), entry.begin(), entry.end());
        if (previous >= 0 && table.size() < 4096) {
            auto grown = table[static_cast<std::size_t>(previous)];
            grown.push_back(entry[0]);
            table.push_back(grown);
            if (table.size() == (std::size_t{1} << width) && width < 12) ++width;
        }
        previous = code;
    }
    return out;
}

struct Decoded {
    int width = 0, height = 0, frames = 0;
    std::vector<std::uint8_t> rgba; // frames one after another
    std::vector<int> delays;        // ms
};

Decoded decodeGif(const std::vector<std::uint8_t>& bytes) {
    Decoded d;
    int* delays = nullptr;
    int comp = 0;
    stbi_uc* px = stbi_load_gif_from_memory(bytes.data(), static_cast<int>(bytes.size()), &delays, &d.width, &d.height,
                                            &d.frames, &comp, 4);
    if (!px) {
        ADD_FAILURE() << "stb_image could not read the GIF: " << stbi_failure_reason();
        return d;
    }
    d.rgba.assign(px, px + static_cast<std::size_t>(d.width) * d.height * 4 * d.frames);
    if (delays) d.delays.assign(delays, delays + d.frames);
    stbi_image_free(px);
    stbi_image_free(delays);
    return d;
}

} // namespace

TEST(Lzw, RoundTripsRandomAndRepetitiveDataThroughDictionaryResets) {
    std::mt19937 rng(7);
    for (int minCodeSize : {2, 4, 8}) {
        const int colours = 1 << minCodeSize;
        for (int kind = 0; kind < 3; ++kind) {
            std::vector<std::uint8_t> in(kind == 2 ? 1 : 70000);
            for (std::size_t i = 0; i < in.size(); ++i)
                in[i] = static_cast<std::uint8_t>(kind == 0 ? rng() % colours : (i / 37) % 3);
            const auto packed = lzwCompress(in.data(), in.size(), minCodeSize);
            EXPECT_EQ(lzwDecode(packed, minCodeSize), in) << "min code size " << minCodeSize << " kind " << kind;
            if (kind == 1) {
                EXPECT_LT(packed.size(), in.size() / 10); // repetitive data compresses
            }
        }
    }
}

TEST(GifEncoder, FramesDecodeBackWithTheirCountSizeAndPixels) {
    const int w = 40, h = 30;
    const std::vector<Rgb> extra{{20, 24, 40}, {250, 200, 60}};
    auto made = GifEncoder::create(w, h, standardPalette(extra));
    ASSERT_TRUE(made.ok()) << made.error().message;
    GifEncoder gif = std::move(made).value();
    std::vector<std::uint8_t> frame(static_cast<std::size_t>(w) * h * 4);
    auto set = [&](int x, int y, Rgb c) {
        std::uint8_t* p = &frame[(static_cast<std::size_t>(y) * w + x) * 4];
        p[0] = c.r;
        p[1] = c.g;
        p[2] = c.b;
        p[3] = 255;
    };
    const int frames = 12;
    for (int f = 0; f < frames; ++f) {
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) set(x, y, {20, 24, 40});       // the background
        for (int y = 5; y < 9; ++y) set(3 + 3 * f, y, {250, 200, 60}); // a bar that walks right
        set(0, 29, {255, 0, 0});                                       // a cube colour, exact
        gif.addFrame(frame.data(), w * 4, 3);
    }
    EXPECT_EQ(gif.frameCount(), frames);
    const Decoded d = decodeGif(gif.finish());
    ASSERT_EQ(d.frames, frames);
    ASSERT_EQ(d.width, w);
    ASSERT_EQ(d.height, h);
    auto at = [&](int f, int x, int y) {
        const std::uint8_t* p = &d.rgba[((static_cast<std::size_t>(f) * h + y) * w + x) * 4];
        return Rgb{p[0], p[1], p[2]};
    };
    for (int f = 0; f < frames; ++f) {
        EXPECT_EQ(at(f, 3 + 3 * f, 6), (Rgb{250, 200, 60})) << "frame " << f;
        EXPECT_EQ(at(f, 3 + 3 * f + 1, 6), (Rgb{20, 24, 40})) << "frame " << f;
        if (f > 0) {
            EXPECT_EQ(at(f, 3 + 3 * (f - 1), 6), (Rgb{20, 24, 40})) << "old bar erased, frame " << f;
        }
        EXPECT_EQ(at(f, 0, 29), (Rgb{255, 0, 0}));
        EXPECT_EQ(at(f, 39, 0), (Rgb{20, 24, 40}));
    }
    ASSERT_EQ(d.delays.size(), static_cast<std::size_t>(frames));
    EXPECT_EQ(d.delays[0], 30); // 3 cs = 30 ms
}

TEST(GifEncoder, UnlistedColoursMapToTheNearestPaletteColour) {
    auto made = GifEncoder::create(2, 1, {{0, 0, 0}, {255, 255, 255}});
    ASSERT_TRUE(made.ok());
    GifEncoder gif = std::move(made).value();
    const std::uint8_t px[] = {30, 40, 20, 255, 200, 210, 190, 255};
    gif.addFrame(px, 8, 0);
    gif.addFrame(px, 8, 0); // unchanged: stored as a 1×1 frame
    const Decoded d = decodeGif(gif.finish());
    ASSERT_EQ(d.frames, 2);
    for (int f = 0; f < 2; ++f) {
        EXPECT_EQ(d.rgba[static_cast<std::size_t>(f) * 8 + 0], 0);
        EXPECT_EQ(d.rgba[static_cast<std::size_t>(f) * 8 + 4], 255);
    }
}

TEST(GifEncoder, RefusesSizesAndPalettesOutOfRange) {
    EXPECT_FALSE(GifEncoder::create(0, 10, standardPalette()).ok());
    EXPECT_FALSE(GifEncoder::create(10, 70000, standardPalette()).ok());
    EXPECT_FALSE(GifEncoder::create(10, 10, {}).ok());
    EXPECT_FALSE(GifEncoder::create(10, 10, std::vector<Rgb>(257)).ok());
    auto r = GifEncoder::create(10, 10, standardPalette());
    ASSERT_TRUE(r.ok());
    const auto s = r.value().writeFile("/nonexistent-dir/x.gif");
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("/nonexistent-dir/x.gif"), std::string::npos);
}
