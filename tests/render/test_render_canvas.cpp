// The software canvas, its font, the scene drawing and PNG output, read back with stb_image.
#include <gtest/gtest.h>

#include <SDL.h>
#include <stb/stb_image.h> // implementation linked from Debian's libstb through umirope_render

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "umirope_render/canvas.hpp"
#include "umirope_render/compare_view.hpp"
#include "umirope_render/png.hpp"
#include "umirope_render/scene.hpp"
#include "umirope_tools/experiment.hpp"

using namespace umirope;
using namespace umirope::render;

namespace {

constexpr Color kRed{255, 0, 0};
constexpr Color kClear{0, 0, 0, 0};

int countColor(const Canvas& c, Color col) {
    int n = 0;
    for (int y = 0; y < c.height(); ++y)
        for (int x = 0; x < c.width(); ++x) n += c.pixel(x, y) == col ? 1 : 0;
    return n;
}

std::string tempPath(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return (std::filesystem::temp_directory_path() / ("umirope-" + std::string(info->name()) + "-" + name)).string();
}

} // namespace

TEST(Canvas, StartsTransparentInRgba32WithItsSize) {
    Canvas c(40, 30);
    ASSERT_TRUE(c.valid());
    EXPECT_EQ(c.width(), 40);
    EXPECT_EQ(c.height(), 30);
    EXPECT_EQ(c.surface()->w, 40);
    EXPECT_EQ(c.surface()->h, 30);
    EXPECT_EQ(c.surface()->format->format, static_cast<Uint32>(SDL_PIXELFORMAT_RGBA32));
    EXPECT_EQ(countColor(c, kClear), 40 * 30);
    EXPECT_EQ(c.pixel(-1, 0), kClear);
    EXPECT_EQ(c.pixel(40, 0), kClear);
}

TEST(Canvas, HorizontalLineCoversExactlyItsPixels) {
    Canvas c(20, 12);
    c.line({2.5f, 5.5f}, {10.5f, 5.5f}, kRed);
    for (int x = 0; x < 20; ++x)
        for (int y = 0; y < 12; ++y) EXPECT_EQ(c.pixel(x, y) == kRed, y == 5 && x >= 2 && x <= 10) << x << "," << y;
}

TEST(Canvas, DiagonalLineHasOnePixelPerColumnWithNoGaps) {
    Canvas c(32, 32);
    const Vec2<float> a{1.5f, 2.5f}, b{29.5f, 16.5f}; // slope 1/2
    c.line(a, b, kRed);
    int prevY = -1;
    for (int x = 1; x <= 29; ++x) {
        std::vector<int> ys;
        for (int y = 0; y < 32; ++y)
            if (c.pixel(x, y) == kRed) ys.push_back(y);
        ASSERT_EQ(ys.size(), 1u) << "column " << x;
        // The pixel holds the line's centre in this column.
        const float centre = a.y + (static_cast<float>(x) + 0.5f - a.x) * 0.5f;
        EXPECT_EQ(ys[0], static_cast<int>(std::floor(centre))) << "column " << x;
        if (prevY >= 0) {
            EXPECT_LE(std::abs(ys[0] - prevY), 1) << "column " << x;
        }
        prevY = ys[0];
    }
    EXPECT_EQ(countColor(c, kRed), 29);
}

TEST(Canvas, ThickLineCoversItsWidthWithRoundCaps) {
    Canvas c(40, 20);
    c.line({10.5f, 10.5f}, {30.5f, 10.5f}, kRed, 5.0f);
    for (int y = 0; y < 20; ++y) EXPECT_EQ(c.pixel(20, y) == kRed, y >= 8 && y <= 12) << y; // centres within 2.5
    // Round caps: pixels beyond the ends within the half width, none outside it.
    EXPECT_EQ(c.pixel(8, 10), kRed);
    EXPECT_NE(c.pixel(7, 10), kRed);
    EXPECT_EQ(c.pixel(32, 10), kRed);
    EXPECT_NE(c.pixel(33, 10), kRed);
    EXPECT_NE(c.pixel(8, 8), kRed); // the cap is round, not square (centre 2.83 px away)
}

TEST(Canvas, FillCircleCoversThePixelsWhoseCentreIsInside) {
    Canvas c(30, 30);
    const Vec2<float> centre{14.2f, 15.7f};
    const float r = 6.3f;
    c.fillCircle(centre, r, kRed);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x) {
            const float dx = static_cast<float>(x) + 0.5f - centre.x, dy = static_cast<float>(y) + 0.5f - centre.y;
            EXPECT_EQ(c.pixel(x, y) == kRed, dx * dx + dy * dy <= r * r) << x << "," << y;
        }
    Canvas tiny(4, 4);
    tiny.fillCircle({2.3f, 1.6f}, 0.1f, kRed); // smaller than a pixel: still the pixel holding it
    EXPECT_EQ(tiny.pixel(2, 1), kRed);
    EXPECT_EQ(countColor(tiny, kRed), 1);
}

TEST(Canvas, RectanglesAndPrimitivesClipToTheCanvasAndTheClipRectangle) {
    Canvas c(10, 10);
    c.fillRect(-5, -5, 8, 8, kRed); // covers 0..2 × 0..2
    EXPECT_EQ(countColor(c, kRed), 9);
    c.line({-1000.0f, -3000.0f}, {1.0e9f, 5.0e8f}, kRed, 3.0f); // far outside: no crash
    c.fillCircle({NAN, 3.0f}, 4.0f, kRed);                      // not finite: nothing
    c.clear(kClear);
    c.setClip(2, 3, 4, 2);
    c.clear(kRed);
    EXPECT_EQ(countColor(c, kRed), 8);
    EXPECT_EQ(c.pixel(2, 3), kRed);
    EXPECT_EQ(c.pixel(5, 4), kRed);
    EXPECT_NE(c.pixel(6, 4), kRed);
    c.resetClip();
    c.clear(kRed);
    EXPECT_EQ(countColor(c, kRed), 100);
    c.strokeRect(0, 0, 10, 10, kClear);
    EXPECT_EQ(countColor(c, kClear), 36);
}

TEST(Canvas, TextDrawsTheGlyphBitsAtEachScale) {
    for (int k : {1, 3}) {
        Canvas c(40, 30);
        const int w = c.text(1, 2, "A7", kRed, k);
        EXPECT_EQ(w, Canvas::textWidth("A7", k));
        EXPECT_EQ(w, (2 * Canvas::kAdvance - 1) * k);
        for (int glyph = 0; glyph < 2; ++glyph) {
            const std::uint8_t* rows = glyphRows(glyph == 0 ? 'A' : '7');
            for (int row = 0; row < Canvas::kGlyphHeight; ++row)
                for (int col = 0; col < Canvas::kGlyphWidth; ++col) {
                    const bool on = rows[row] & (0x10u >> col);
                    const int x = 1 + (glyph * Canvas::kAdvance + col) * k, y = 2 + row * k;
                    EXPECT_EQ(c.pixel(x + k - 1, y + k - 1) == kRed, on) << glyph << " " << row << " " << col;
                }
        }
    }
    EXPECT_EQ(Canvas::textWidth("ab\nlonger"), 6 * Canvas::kAdvance - 1);
    EXPECT_EQ(Canvas::textWidth(""), 0);
}

TEST(Font, EveryPrintableGlyphIsDrawnAndDistinct) {
    std::set<std::vector<std::uint8_t>> shapes;
    for (int ch = 33; ch <= 126; ++ch) {
        const std::uint8_t* rows = glyphRows(static_cast<char>(ch));
        int bits = 0;
        for (int r = 0; r < 7; ++r) {
            EXPECT_EQ(rows[r] & ~0x1Fu, 0u) << "glyph " << ch << " is wider than 5 columns";
            bits += __builtin_popcount(rows[r]);
        }
        EXPECT_GT(bits, 0) << "glyph " << ch;
        shapes.insert(std::vector<std::uint8_t>(rows, rows + 7));
    }
    EXPECT_EQ(shapes.size(), 94u); // no two characters look the same
    for (int r = 0; r < 7; ++r) EXPECT_EQ(glyphRows(' ')[r], 0);
    EXPECT_EQ(glyphRows('\x01'), glyphRows('?'));
}

TEST(Png, WrittenFileReadsBackWithItsSizeAndPixels) {
    Canvas c(37, 23);
    c.clear(Color{10, 20, 30});
    c.setPixel(0, 0, Color{255, 0, 0});
    c.setPixel(36, 22, Color{0, 255, 0});
    c.setPixel(5, 7, Color{1, 2, 3, 128});
    c.line({0.5f, 11.5f}, {36.5f, 11.5f}, Color{200, 100, 50});
    const std::string path = tempPath("rt.png");
    ASSERT_TRUE(writePng(c.surface(), path).ok());
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 4);
    ASSERT_NE(px, nullptr) << stbi_failure_reason();
    EXPECT_EQ(w, 37);
    EXPECT_EQ(h, 23);
    EXPECT_EQ(n, 4);
    auto at = [&](int x, int y) {
        const unsigned char* p = px + (static_cast<std::size_t>(y) * 37 + static_cast<std::size_t>(x)) * 4;
        return Color{p[0], p[1], p[2], p[3]};
    };
    EXPECT_EQ(at(0, 0), (Color{255, 0, 0}));
    EXPECT_EQ(at(36, 22), (Color{0, 255, 0}));
    EXPECT_EQ(at(5, 7), (Color{1, 2, 3, 128}));
    EXPECT_EQ(at(20, 11), (Color{200, 100, 50}));
    EXPECT_EQ(at(20, 12), (Color{10, 20, 30}));
    stbi_image_free(px);
    std::filesystem::remove(path);
}

TEST(Png, ConvertsOtherSurfaceFormats) {
    SDL_Surface* s = SDL_CreateRGBSurfaceWithFormat(0, 3, 2, 32, SDL_PIXELFORMAT_ARGB8888);
    ASSERT_NE(s, nullptr);
    SDL_FillRect(s, nullptr, SDL_MapRGBA(s->format, 9, 99, 199, 255));
    const std::string path = tempPath("argb.png");
    ASSERT_TRUE(writePng(s, path).ok());
    SDL_FreeSurface(s);
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 4);
    ASSERT_NE(px, nullptr);
    EXPECT_EQ(w, 3);
    EXPECT_EQ(h, 2);
    EXPECT_EQ(px[0], 9);
    EXPECT_EQ(px[1], 99);
    EXPECT_EQ(px[2], 199);
    stbi_image_free(px);
    std::filesystem::remove(path);
}

TEST(Png, UnwritablePathIsAnErrorNamingIt) {
    Canvas c(4, 4);
    const auto err = writePng(c.surface(), "/nonexistent-umirope-dir/out.png");
    ASSERT_FALSE(err.ok());
    EXPECT_NE(err.error().message.find("/nonexistent-umirope-dir/out.png"), std::string::npos) << err.error().message;
    EXPECT_NE(err.error().message.find("No such file"), std::string::npos) << err.error().message;
    const auto dir = writePng(c.surface(), std::filesystem::temp_directory_path().string());
    ASSERT_FALSE(dir.ok());
    EXPECT_FALSE(writePng(nullptr, tempPath("null.png")).ok());
    EXPECT_FALSE(writePng(c.surface(), "").ok());
}

TEST(SceneDraw, RopeShowsItsEndsBendsAndDimmerInnerPart) {
    RopeDef<float> def{.endA = {10.0f, 40.0f},
                       .endB = {80.0f, 30.0f},
                       .bends = {{10.0f, 10.0f}, {50.0f, 10.0f}, {50.0f, 30.0f}},
                       .length = 30.0f + 40.0f + 20.0f + 30.0f,
                       .kindA = EndKind::Hooked};
    auto rope = Rope::create(def);
    ASSERT_TRUE(rope.ok());
    Canvas c(100, 60);
    const RopeStyle style;
    drawRope(c, rope.value(), View{}, style);
    EXPECT_EQ(c.pixel(10, 40), style.lockedEnd); // locked end A: a square, its corner filled too
    EXPECT_EQ(c.pixel(12, 42), style.lockedEnd);
    EXPECT_EQ(c.pixel(80, 30), style.freeEnd); // free end B: a disc
    EXPECT_NE(c.pixel(82, 32), style.freeEnd); // ... without the square's corners
    EXPECT_EQ(c.pixel(10, 10), style.bend);    // every bend a dot
    EXPECT_EQ(c.pixel(50, 10), style.bend);
    EXPECT_EQ(c.pixel(10, 25), style.rope);   // A's segment is awake
    EXPECT_EQ(c.pixel(30, 10), style.asleep); // the inner part is drawn dimmer
    EXPECT_EQ(c.pixel(50, 20), style.asleep);
    EXPECT_EQ(c.pixel(65, 30), style.rope); // B's segment is awake
    EXPECT_EQ(c.pixel(30, 30), kClear);     // nothing elsewhere
}

TEST(SceneDraw, TileMapFillsItsSolidTilesThroughTheView) {
    auto map = TileMap::fromAscii("#..\n.#.\n", 8);
    ASSERT_TRUE(map.ok());
    Canvas c(60, 40);
    drawTileMap(c, map.value(), View{{4.0f, 2.0f}, 2.0f}, kRed);
    EXPECT_EQ(countColor(c, kRed), 2 * 16 * 16);
    EXPECT_EQ(c.pixel(4, 2), kRed); // tile (0, 0) at 4 + 0..15, 2 + 0..15
    EXPECT_EQ(c.pixel(19, 17), kRed);
    EXPECT_EQ(c.pixel(20, 18), kRed); // tile (1, 1) starts at 4 + 16, 2 + 16
    EXPECT_EQ(c.pixel(35, 33), kRed);
    EXPECT_NE(c.pixel(20, 17), kRed);
    EXPECT_NE(c.pixel(36, 33), kRed);
    EXPECT_NE(c.pixel(20, 2), kRed);
}

TEST(CompareView, GridDrawsEachRopeWhereTheSimulationHasIt) {
    auto made = runCompare(CompareDef{}, 120);
    ASSERT_TRUE(made.ok());
    const CompareExperiment& ex = made.value();
    const Vec2<int> size = compareGridSize(ex, 2);
    Canvas c(size.x, size.y);
    drawCompareGrid(c, ex, 2);
    const RopeStyle style;
    std::set<std::pair<float, float>> cells;
    for (std::size_t i = 0; i < ex.variantCount(); ++i) {
        const View view = compareCellView(ex, i, 2);
        cells.insert({view.offset.x, view.offset.y});
        const Vec2<float> a = view.toCanvas(ex.rope(i).endA().position);
        const Vec2<float> b = view.toCanvas(ex.rope(i).endB().position);
        const Color atA = c.pixel(static_cast<int>(a.x), static_cast<int>(a.y));
        EXPECT_EQ(atA, ex.rope(i).endA().held() ? style.lockedEnd : style.freeEnd) << i;
        EXPECT_EQ(c.pixel(static_cast<int>(b.x), static_cast<int>(b.y)), style.freeEnd) << i;
        // Every bend (pulley) is drawn where it is.
        for (const auto& bend : ex.rope(i).bends()) {
            const Vec2<float> p = view.toCanvas(bend.point);
            const float clearance = (style.endRadius + 2.0f) * 2.0f; // an end drawn over it hides it
            if (std::hypot(p.x - a.x, p.y - a.y) < clearance || std::hypot(p.x - b.x, p.y - b.y) < clearance) continue;
            EXPECT_EQ(c.pixel(static_cast<int>(p.x), static_cast<int>(p.y)), style.bend) << i;
        }
    }
    EXPECT_EQ(cells.size(), ex.variantCount()); // each variant has its own cell
    // The picture written by `umirope compare --png` decodes to the same size.
    const std::string path = tempPath("grid.png");
    const std::string cmd =
        std::string(UMIROPE_BIN_DIR) + "/umirope compare --frames 120 --png " + path + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 4);
    ASSERT_NE(px, nullptr);
    EXPECT_EQ(w, size.x);
    EXPECT_EQ(h, size.y);
    // Same frame, same drawing: the CLI's picture equals ours pixel for pixel.
    int differ = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned char* p =
                px + (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4;
            differ += Color{p[0], p[1], p[2], p[3]} == c.pixel(x, y) ? 0 : 1;
        }
    EXPECT_EQ(differ, 0);
    stbi_image_free(px);
    std::filesystem::remove(path);
}

TEST(Canvas, DrawImageCopiesOpaquePixelsSkipsTransparentOnesAndMirrors) {
    const Color red{200, 10, 10}, blue{10, 10, 200};
    const Image img = imageFromArt({"R.B", "RRR"}, {{'R', red}, {'B', blue}});
    ASSERT_EQ(img.width, 3);
    ASSERT_EQ(img.height, 2);
    EXPECT_EQ(img.at(1, 0).a, 0); // '.' is transparent
    EXPECT_EQ(img.at(5, 5), (Color{0, 0, 0, 0}));
    Canvas c(8, 4);
    const Color back{1, 2, 3};
    c.clear(back);
    c.drawImage(img, 0, 0, 3, 2, 1, 1);
    EXPECT_EQ(c.pixel(1, 1), red);
    EXPECT_EQ(c.pixel(2, 1), back); // skipped, not overwritten
    EXPECT_EQ(c.pixel(3, 1), blue);
    EXPECT_EQ(c.pixel(2, 2), red);
    c.drawImage(img, 0, 0, 3, 2, 4, 1, true); // mirrored left to right
    EXPECT_EQ(c.pixel(4, 1), blue);
    EXPECT_EQ(c.pixel(6, 1), red);
    c.drawImage(img, 0, 0, 3, 2, 6, 3); // clipped at the canvas edge: no crash
    EXPECT_EQ(c.pixel(6, 3), red);
}

TEST(Canvas, DecodeImageReadsAPngAndRefusesGarbage) {
    const std::uint8_t junk[] = {1, 2, 3, 4, 5};
    const auto bad = decodeImage(junk, sizeof junk);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message.rfind("cannot decode the image: ", 0), 0u) << bad.error().message;
    EXPECT_FALSE(decodeImage(junk, 0).ok());
    // A PNG written by writePng reads back pixel for pixel.
    Canvas c(3, 2);
    c.clear({9, 8, 7});
    c.setPixel(2, 1, {250, 0, 100});
    const std::string path = ::testing::TempDir() + "/umirope_decode.png";
    ASSERT_TRUE(writePng(c.surface(), path).ok());
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::remove(path.c_str());
    const auto good = decodeImage(bytes.data(), bytes.size());
    ASSERT_TRUE(good.ok()) << good.error().message;
    EXPECT_EQ(good.value().width, 3);
    EXPECT_EQ(good.value().at(2, 1), (Color{250, 0, 100}));
    EXPECT_EQ(good.value().at(0, 0), (Color{9, 8, 7}));
}
