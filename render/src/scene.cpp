#include "umirope_render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "umirope/debug_draw.hpp"

namespace umirope::render {

bool shapeCovers(TileShape shape, float u, float v) {
    switch (shape) {
    case TileShape::Empty:
        return false;
    case TileShape::Full:
        return true;
    case TileShape::SlopeBR:
        return u + v > 1.0f;
    case TileShape::SlopeBL:
        return v > u;
    case TileShape::SlopeTR:
        return v < u;
    case TileShape::SlopeTL:
        return u + v < 1.0f;
    }
    return false;
}

bool beltStripe(float x, float speed, std::uint64_t frame) {
    // The pattern repeats every 4 px, so the offset is taken modulo 4 first (frames stay exact).
    const float period = 4.0f;
    const float shift = std::fmod(static_cast<float>(frame % 4096) * speed, period);
    const float at = std::fmod(x - shift, period);
    return (at < 0.0f ? at + period : at) < 2.0f;
}

void drawTileMap(Canvas& canvas, const TileMap& map, const View& view, Color solid, std::uint64_t frame) {
    const float ts = static_cast<float>(map.tileSize());
    const Color stripe{static_cast<std::uint8_t>(solid.r / 2), static_cast<std::uint8_t>(solid.g / 2),
                       static_cast<std::uint8_t>(solid.b / 2), solid.a};
    for (int cy = 0; cy < map.height(); ++cy) {
        for (int cx = 0; cx < map.width(); ++cx) {
            const TileShape shape = map.shape(cx, cy);
            if (shape == TileShape::Empty) continue;
            const Vec2<float> p0 = view.toCanvas({static_cast<float>(cx) * ts, static_cast<float>(cy) * ts});
            const Vec2<float> p1 = view.toCanvas({static_cast<float>(cx + 1) * ts, static_cast<float>(cy + 1) * ts});
            const int x0 = static_cast<int>(std::lround(p0.x)), y0 = static_cast<int>(std::lround(p0.y));
            const int x1 = static_cast<int>(std::lround(p1.x)), y1 = static_cast<int>(std::lround(p1.y));
            if (shape == TileShape::Full) {
                canvas.fillRect(x0, y0, x1 - x0, y1 - y0, solid);
            } else { // a slope: the pixels whose centres lie in its triangle
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x)
                        if (shapeCovers(shape, (static_cast<float>(x - x0) + 0.5f) / static_cast<float>(x1 - x0),
                                        (static_cast<float>(y - y0) + 0.5f) / static_cast<float>(y1 - y0)))
                            canvas.setPixel(x, y, solid);
            }
            const float speed = map.beltSpeed(cx, cy);
            if (speed == 0.0f) continue;
            // The belt's top face: a band a quarter of the tile deep, striped, the stripes moving.
            const int band = std::max(1, (y1 - y0) / 4);
            for (int x = x0; x < x1; ++x) {
                const float mapX = static_cast<float>(cx) * ts +
                                   (static_cast<float>(x - x0) + 0.5f) * ts / static_cast<float>(x1 - x0);
                if (beltStripe(mapX, speed, frame))
                    for (int y = y0; y < y0 + band; ++y) canvas.setPixel(x, y, stripe);
            }
        }
    }
}

namespace {

void drawEnd(Canvas& canvas, Vec2<float> at, bool locked, const RopeStyle& style, float scale) {
    const float r = style.endRadius * scale;
    if (locked) {
        const int half = std::max(1, static_cast<int>(std::lround(r)));
        const int x = static_cast<int>(std::floor(at.x)) - half, y = static_cast<int>(std::floor(at.y)) - half;
        canvas.fillRect(x - 1, y - 1, 2 * half + 3, 2 * half + 3, style.outline);
        canvas.fillRect(x, y, 2 * half + 1, 2 * half + 1, style.lockedEnd);
    } else {
        canvas.fillCircle(at, r + 1.0f, style.outline);
        canvas.fillCircle(at, r, style.freeEnd);
    }
}

// The core's debug drawing (debug_draw.hpp) onto the canvas: the end segments awake, the inner
// part (whose length the rope caches) "asleep", bends as dots, held ends as squares.
class CanvasRopeDraw final : public DebugDraw {
public:
    CanvasRopeDraw(Canvas& canvas, const View& view, const RopeStyle& style)
        : canvas_(canvas), view_(view), style_(style) {}
    void segment(Vec2<float> a, Vec2<float> b, DebugKind kind) override {
        canvas_.line(view_.toCanvas(a), view_.toCanvas(b),
                     kind == DebugKind::InnerSegment ? style_.asleep : style_.rope, style_.thickness * view_.scale);
    }
    void point(Vec2<float> p, DebugKind kind) override {
        if (kind == DebugKind::Bend)
            canvas_.fillCircle(view_.toCanvas(p), style_.bendRadius * view_.scale, style_.bend);
        else
            drawEnd(canvas_, view_.toCanvas(p), kind == DebugKind::HeldEnd, style_, view_.scale);
    }

private:
    Canvas& canvas_;
    const View& view_;
    const RopeStyle& style_;
};

} // namespace

void drawRopePolyline(Canvas& canvas, std::span<const Vec2<float>> points, bool lockedA, bool lockedB, const View& view,
                      const RopeStyle& style) {
    CanvasRopeDraw draw(canvas, view, style);
    umirope::drawRopePolyline<float>(points, lockedA, lockedB, draw);
}

void drawRope(Canvas& canvas, const Rope& rope, const View& view, const RopeStyle& style) {
    std::vector<Vec2<float>> pts;
    rope.points(pts);
    drawRopePolyline(canvas, pts, rope.endA().held(), rope.endB().held(), view, style);
}

int drawLabel(Canvas& canvas, int x, int y, std::string_view text, Color ink, Color box, int scale) {
    const int k = std::max(scale, 1);
    int lines = 1;
    for (char ch : text)
        if (ch == '\n') ++lines;
    const int w = Canvas::textWidth(text, k) + 2 * k;
    const int h = ((lines - 1) * Canvas::kLineHeight + Canvas::kGlyphHeight) * k + 2 * k;
    canvas.fillRect(x, y, w, h, box);
    canvas.text(x + k, y + k, text, ink, k);
    return w;
}

} // namespace umirope::render
