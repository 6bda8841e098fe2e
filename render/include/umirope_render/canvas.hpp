#pragma once
/// @file canvas.hpp
/// A software canvas: an SDL_Surface in RGBA32 with our own drawing primitives. Needs no
/// display and no SDL_Init, so the same code draws into the demo window and into PNG files.
///
/// Sections: Color · View · Image · Canvas.
///
/// Canvas coordinates are px, x right, y down; pixel (x, y) covers [x, x+1) × [y, y+1), so its
/// centre is (x + 0.5, y + 0.5). Shapes given in float coordinates cover the pixels whose centre
/// they contain. Every primitive clips to the canvas; drawing overwrites (no blending).

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "umirope/result.hpp"
#include "umirope/vec2.hpp"

struct SDL_Surface;

namespace umirope::render {

/// An 8-bit-per-channel colour; a = 255 is opaque.
struct Color {
    std::uint8_t r = 0; ///< red, 0..255
    std::uint8_t g = 0; ///< green, 0..255
    std::uint8_t b = 0; ///< blue, 0..255
    std::uint8_t a = 255; ///< alpha, 0..255 (stored, not blended)
    friend constexpr bool operator==(Color, Color) = default;
};

/// Maps scene coordinates (px of the simulation) to canvas coordinates: offset + p × scale.
struct View {
    Vec2<float> offset{}; ///< canvas px where the scene's origin lands
    float scale = 1.0f;   ///< canvas px per scene px (whole numbers keep the pixel look)

    /// Canvas position of scene point p, px.
    constexpr Vec2<float> toCanvas(Vec2<float> p) const { return offset + p * scale; }
};

/// A small RGBA picture held in memory (a tileset, a sprite), 4 bytes a pixel, red first, rows
/// width × 4 bytes apart.
struct Image {
    int width = 0;                  ///< px
    int height = 0;                 ///< px
    std::vector<std::uint8_t> rgba; ///< width × height × 4 bytes
    /// The pixel at (x, y); transparent black outside.
    Color at(int x, int y) const;
    bool empty() const { return width <= 0 || height <= 0; }
};

/// Decodes a PNG (or any format stb_image reads) held in memory, to RGBA. Refuses what stb_image
/// cannot read, with its reason.
[[nodiscard]] Result<Image> decodeImage(const std::uint8_t* bytes, std::size_t size);

/// A picture drawn as text: one string a row, one character a pixel; '.' and ' ' are transparent
/// and every other character is looked up in key ({character, colour} pairs). Characters
/// missing from key are drawn magenta, so that they show.
Image imageFromArt(std::initializer_list<std::string_view> rows,
                   std::initializer_list<std::pair<char, Color>> key);

/// An RGBA32 software surface and the primitives we draw with. Move-only; owns its surface.
class Canvas {
public:
    /// Width and height of each glyph of the built-in font, canvas px at scale 1.
    static constexpr int kGlyphWidth = 5;
    static constexpr int kGlyphHeight = 7;
    /// Horizontal advance per character and line height, px at scale 1.
    static constexpr int kAdvance = 6;
    static constexpr int kLineHeight = 9;
    /// Largest accepted side, px.
    static constexpr int kMaxSide = 16384;

    /// A canvas of width × height px (each clamped to [1, kMaxSide]), cleared to transparent
    /// black. valid() is false when SDL could not allocate the surface; drawing is then a no-op.
    Canvas(int width, int height);
    ~Canvas();
    Canvas(Canvas&& other) noexcept;
    Canvas& operator=(Canvas&& other) noexcept;
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    bool valid() const { return surface_ != nullptr; }
    /// The surface drawn on (SDL_PIXELFORMAT_RGBA32); owned by the canvas.
    SDL_Surface* surface() { return surface_; }
    const SDL_Surface* surface() const { return surface_; }
    int width() const { return width_; }   ///< px
    int height() const { return height_; } ///< px

    /// Restricts all drawing to the w × h px rectangle whose top-left pixel is (x, y), cut to the
    /// canvas (an empty rectangle blocks all drawing). pixel() still reads everywhere.
    void setClip(int x, int y, int w, int h);
    /// Lets drawing touch the whole canvas again (the default).
    void resetClip();

    /// Fills the whole canvas (inside the clip rectangle) with c.
    void clear(Color c);
    /// Sets one pixel; ignored outside the canvas or the clip rectangle.
    void setPixel(int x, int y, Color c);
    /// The pixel at (x, y); transparent black {0, 0, 0, 0} outside the canvas.
    Color pixel(int x, int y) const;
    /// Fills the w × h px rectangle whose top-left pixel is (x, y).
    void fillRect(int x, int y, int w, int h, Color c);
    /// Draws the 1-px outline of the w × h px rectangle whose top-left pixel is (x, y).
    void strokeRect(int x, int y, int w, int h, Color c);
    /// A straight line from a to b (canvas px). thickness <= 1: one pixel per step along the
    /// major axis, with no gaps; thicker: every pixel whose centre is within thickness/2 of the
    /// segment's axis-perpendicular span, with round caps.
    void line(Vec2<float> a, Vec2<float> b, Color c, float thickness = 1.0f);
    /// Every pixel whose centre is within radius px of centre (at least the pixel holding centre).
    void fillCircle(Vec2<float> centre, float radius, Color c);
    /// Draws text with the built-in 5×7 font (ASCII 32..126; any other byte draws as '?'),
    /// top-left of the first glyph at (x, y), each font pixel a scale × scale block; '\n' starts a
    /// new line. Returns the width drawn, px (of the longest line).
    int text(int x, int y, std::string_view s, Color c, int scale = 1);
    /// Width that text(s, scale) would draw, px.
    static int textWidth(std::string_view s, int scale = 1);
    /// Copies the w × h px part of image whose top-left is (sx, sy) so that its top-left lands on
    /// canvas pixel (x, y), mirrored left to right when flipX. Pixels with alpha below 128 are
    /// skipped (a sprite's or a decoration tile's transparent part); the rest overwrite.
    void drawImage(const Image& image, int sx, int sy, int w, int h, int x, int y, bool flipX = false);

private:
    SDL_Surface* surface_ = nullptr;
    int width_ = 0;
    int height_ = 0;
    int clipX0_ = 0, clipY0_ = 0, clipX1_ = 0, clipY1_ = 0; // drawable pixels: [x0, x1) × [y0, y1)
};

/// The 7 rows of the built-in glyph for character ch (ASCII 32..126; others give '?'); bit 4 of
/// each row is the leftmost of the 5 columns.
const std::uint8_t* glyphRows(char ch);

} // namespace umirope::render
