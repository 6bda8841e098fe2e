#include "umirope_render/canvas.hpp"

#include <SDL.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace umirope::render {

namespace {

// Rounds a float pixel coordinate down to an int, clamped well inside int's range.
int floorToPixel(float v) {
    if (!(v > -1.0e8f)) return -100000000;
    if (!(v < 1.0e8f)) return 100000000;
    return static_cast<int>(std::floor(v));
}

bool finite(Vec2<float> p) { return std::isfinite(p.x) && std::isfinite(p.y); }

} // namespace

Canvas::Canvas(int width, int height)
    : width_(std::clamp(width, 1, kMaxSide)), height_(std::clamp(height, 1, kMaxSide)) {
    surface_ = SDL_CreateRGBSurfaceWithFormat(0, width_, height_, 32, SDL_PIXELFORMAT_RGBA32);
    resetClip();
    if (surface_) clear(Color{0, 0, 0, 0});
}

void Canvas::setClip(int x, int y, int w, int h) {
    const long x0 = std::max<long>(x, 0), y0 = std::max<long>(y, 0);
    const long x1 = std::min<long>(static_cast<long>(x) + std::max(w, 0), width_);
    const long y1 = std::min<long>(static_cast<long>(y) + std::max(h, 0), height_);
    clipX0_ = static_cast<int>(x0);
    clipY0_ = static_cast<int>(y0);
    clipX1_ = static_cast<int>(std::max(x0, x1));
    clipY1_ = static_cast<int>(std::max(y0, y1));
}

void Canvas::resetClip() {
    clipX0_ = 0;
    clipY0_ = 0;
    clipX1_ = width_;
    clipY1_ = height_;
}

Canvas::~Canvas() {
    if (surface_) SDL_FreeSurface(surface_);
}

Canvas::Canvas(Canvas&& other) noexcept
    : surface_(std::exchange(other.surface_, nullptr)), width_(other.width_), height_(other.height_),
      clipX0_(other.clipX0_), clipY0_(other.clipY0_), clipX1_(other.clipX1_), clipY1_(other.clipY1_) {}

Canvas& Canvas::operator=(Canvas&& other) noexcept {
    if (this != &other) {
        if (surface_) SDL_FreeSurface(surface_);
        surface_ = std::exchange(other.surface_, nullptr);
        width_ = other.width_;
        height_ = other.height_;
        clipX0_ = other.clipX0_;
        clipY0_ = other.clipY0_;
        clipX1_ = other.clipX1_;
        clipY1_ = other.clipY1_;
    }
    return *this;
}

void Canvas::setPixel(int x, int y, Color c) {
    if (!surface_ || x < clipX0_ || y < clipY0_ || x >= clipX1_ || y >= clipY1_) return;
    auto* row = static_cast<std::uint8_t*>(surface_->pixels) + static_cast<std::ptrdiff_t>(y) * surface_->pitch;
    std::uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * 4;
    // SDL_PIXELFORMAT_RGBA32 is R, G, B, A in memory order on every platform.
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
}

Color Canvas::pixel(int x, int y) const {
    if (!surface_ || x < 0 || y < 0 || x >= width_ || y >= height_) return Color{0, 0, 0, 0};
    const auto* row =
        static_cast<const std::uint8_t*>(surface_->pixels) + static_cast<std::ptrdiff_t>(y) * surface_->pitch;
    const std::uint8_t* p = row + static_cast<std::ptrdiff_t>(x) * 4;
    return Color{p[0], p[1], p[2], p[3]};
}

void Canvas::clear(Color c) { fillRect(0, 0, width_, height_, c); }

void Canvas::fillRect(int x, int y, int w, int h, Color c) {
    if (!surface_ || w <= 0 || h <= 0) return;
    const long x0 = std::max<long>(x, clipX0_), y0 = std::max<long>(y, clipY0_);
    const long x1 = std::min<long>(static_cast<long>(x) + w, clipX1_);
    const long y1 = std::min<long>(static_cast<long>(y) + h, clipY1_);
    for (long yy = y0; yy < y1; ++yy)
        for (long xx = x0; xx < x1; ++xx) setPixel(static_cast<int>(xx), static_cast<int>(yy), c);
}

void Canvas::strokeRect(int x, int y, int w, int h, Color c) {
    if (w <= 0 || h <= 0) return;
    fillRect(x, y, w, 1, c);
    fillRect(x, y + h - 1, w, 1, c);
    fillRect(x, y, 1, h, c);
    fillRect(x + w - 1, y, 1, h, c);
}

void Canvas::line(Vec2<float> a, Vec2<float> b, Color c, float thickness) {
    if (!surface_ || !finite(a) || !finite(b) || !std::isfinite(thickness)) return;
    const float dx = b.x - a.x, dy = b.y - a.y;
    const bool steep = std::fabs(dy) > std::fabs(dx);
    // Walk the major axis one pixel at a time; fill a span across it around the line's centre.
    const float major0 = steep ? a.y : a.x, major1 = steep ? b.y : b.x;
    const float minor0 = steep ? a.x : a.y, minor1 = steep ? b.x : b.y;
    const float dMajor = major1 - major0;
    const float slope = dMajor == 0.0f ? 0.0f : (minor1 - minor0) / dMajor;
    const bool thick = thickness > 1.0f;
    // Half the span across the major axis: a perpendicular half-width of thickness/2 spans
    // (thickness/2)·sqrt(1 + slope²) along the minor axis.
    const float half = thick ? 0.5f * thickness * std::sqrt(1.0f + slope * slope) : 0.5f;
    // Clip the walk to the canvas (plus the span) so a huge line costs at most the canvas.
    const float majorLimit = static_cast<float>(steep ? height_ : width_);
    int i0 = floorToPixel(std::min(major0, major1));
    int i1 = floorToPixel(std::max(major0, major1));
    i0 = std::max(i0, 0);
    i1 = std::min(i1, static_cast<int>(majorLimit) - 1);
    for (int i = i0; i <= i1; ++i) {
        const float m = static_cast<float>(i) + 0.5f;
        // Keep the centre on the segment: pixels past the ends belong to the caps.
        const float t = std::clamp(m, std::min(major0, major1), std::max(major0, major1));
        const float centre = minor0 + (t - major0) * slope;
        int j0, j1;
        if (thick) {
            j0 = -floorToPixel(-(centre - half - 0.5f)); // first pixel centre inside the span
            j1 = floorToPixel(centre + half - 0.5f);
            if (j1 < j0) j0 = j1 = floorToPixel(centre);
        } else {
            j0 = j1 = floorToPixel(centre);
        }
        for (int j = j0; j <= j1; ++j) {
            if (steep) setPixel(j, i, c);
            else setPixel(i, j, c);
        }
    }
    if (thick) {
        fillCircle(a, 0.5f * thickness, c);
        fillCircle(b, 0.5f * thickness, c);
    }
}

void Canvas::fillCircle(Vec2<float> centre, float radius, Color c) {
    if (!surface_ || !finite(centre) || !std::isfinite(radius)) return;
    const float r = std::max(radius, 0.0f);
    setPixel(floorToPixel(centre.x), floorToPixel(centre.y), c);
    const int x0 = std::max(floorToPixel(centre.x - r), 0), x1 = std::min(floorToPixel(centre.x + r), width_ - 1);
    const int y0 = std::max(floorToPixel(centre.y - r), 0), y1 = std::min(floorToPixel(centre.y + r), height_ - 1);
    const float r2 = r * r;
    for (int y = y0; y <= y1; ++y) {
        const float py = static_cast<float>(y) + 0.5f - centre.y;
        for (int x = x0; x <= x1; ++x) {
            const float px = static_cast<float>(x) + 0.5f - centre.x;
            if (px * px + py * py <= r2) setPixel(x, y, c);
        }
    }
}

int Canvas::textWidth(std::string_view s, int scale) {
    const int k = std::max(scale, 1);
    int widest = 0, count = 0;
    for (char ch : s) {
        if (ch == '\n') {
            widest = std::max(widest, count);
            count = 0;
        } else {
            ++count;
        }
    }
    widest = std::max(widest, count);
    // The last glyph has no trailing gap.
    return widest == 0 ? 0 : (widest * kAdvance - (kAdvance - kGlyphWidth)) * k;
}

int Canvas::text(int x, int y, std::string_view s, Color c, int scale) {
    const int k = std::max(scale, 1);
    int cx = x, cy = y;
    for (char ch : s) {
        if (ch == '\n') {
            cx = x;
            cy += kLineHeight * k;
            continue;
        }
        const std::uint8_t* rows = glyphRows(ch);
        for (int row = 0; row < kGlyphHeight; ++row)
            for (int col = 0; col < kGlyphWidth; ++col)
                if (rows[row] & (0x10u >> col)) fillRect(cx + col * k, cy + row * k, k, k, c);
        cx += kAdvance * k;
    }
    return textWidth(s, k);
}

void Canvas::drawImage(const Image& image, int sx, int sy, int w, int h, int x, int y, bool flipX) {
    if (!surface_ || image.empty()) return;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const Color c = image.at(sx + (flipX ? w - 1 - i : i), sy + j);
            if (c.a >= 128) setPixel(x + i, y + j, c);
        }
}

Color Image::at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return {0, 0, 0, 0};
    const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
    return {p[0], p[1], p[2], p[3]};
}

Result<Image> decodeImage(const std::uint8_t* bytes, std::size_t size) {
    Image img;
    int comp = 0;
    stbi_uc* px = size > 0 && size < (std::size_t{1} << 30)
                      ? stbi_load_from_memory(bytes, static_cast<int>(size), &img.width, &img.height, &comp, 4)
                      : nullptr;
    if (!px)
        return Error{std::string("cannot decode the image: ") + (stbi_failure_reason() ? stbi_failure_reason() : "no data")};
    img.rgba.assign(px, px + static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4);
    stbi_image_free(px);
    return img;
}

Image imageFromArt(std::initializer_list<std::string_view> rows, std::initializer_list<std::pair<char, Color>> key) {
    Image img;
    img.height = static_cast<int>(rows.size());
    for (std::string_view r : rows) img.width = std::max(img.width, static_cast<int>(r.size()));
    img.rgba.assign(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4, 0);
    int y = 0;
    for (std::string_view r : rows) {
        for (std::size_t x = 0; x < r.size(); ++x) {
            const char ch = r[x];
            if (ch == '.' || ch == ' ') continue;
            Color c{255, 0, 255};
            for (const auto& [k, v] : key)
                if (k == ch) c = v;
            std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + x) * 4];
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
            p[3] = c.a;
        }
        ++y;
    }
    return img;
}

} // namespace umirope::render
