#include "umirope_render/compare_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "umirope_render/scene.hpp"

namespace umirope::render {

namespace {

// Layout at scale 1, px.
constexpr int kMargin = 8;
constexpr int kTitle = 14;                            // title line
constexpr int kHeader = 12;                           // column headers
constexpr int kRowLabel = 74;                         // row labels on the left
constexpr int kGap = 8;                               // between cells
constexpr int kNumbers = 3 * Canvas::kLineHeight + 4; // the numbers under each scene
constexpr int kLegend = 14;                           // the key at the bottom

constexpr Color kBackground{18, 20, 26};
constexpr Color kSceneBox{32, 36, 46};
constexpr Color kBorder{70, 76, 92};
constexpr Color kInk{225, 228, 235};
constexpr Color kDimInk{150, 156, 170};
constexpr Color kStart{110, 116, 130};
constexpr Color kTrail{66, 108, 142};

struct Layout {
    int columns = 0;
    int cellW = 0;
    int cellH = 0;
    int sceneW = 0;
    int sceneH = 0;
};

Layout layoutOf(const CompareExperiment& ex) {
    Layout l;
    l.columns = static_cast<int>(std::max<std::size_t>(ex.metrics().size(), 1));
    l.sceneW = static_cast<int>(std::ceil(ex.def().scene.size.x));
    l.sceneH = static_cast<int>(std::ceil(ex.def().scene.size.y));
    l.cellW = l.sceneW;
    l.cellH = l.sceneH + kNumbers;
    return l;
}

std::string title(std::string_view metric) {
    std::string s(metric);
    if (!s.empty()) s[0] = static_cast<char>(s[0] - 'a' + 'A');
    return s;
}

std::string fmt(const char* format, double a, double b = 0.0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, format, a, b);
    return buf;
}

// A small "+" where an end started.
void startMark(Canvas& c, Vec2<float> p, int k) {
    const float r = 3.0f * static_cast<float>(k);
    c.line({p.x - r, p.y}, {p.x + r, p.y}, kStart, static_cast<float>(k));
    c.line({p.x, p.y - r}, {p.x, p.y + r}, kStart, static_cast<float>(k));
}

} // namespace

Vec2<int> compareGridSize(const CompareExperiment& ex, int scale) {
    const int k = std::max(scale, 1);
    const Layout l = layoutOf(ex);
    const int w = kMargin + kRowLabel + l.columns * l.cellW + (l.columns - 1) * kGap + kMargin;
    const int h = kMargin + kTitle + kHeader + 2 * l.cellH + kGap + kLegend + kMargin;
    return {w * k, h * k};
}

namespace {

// Top-left of variant i's scene box at scale 1, px.
Vec2<int> cellOrigin(const Layout& l, std::size_t i) {
    const int col = static_cast<int>(i % static_cast<std::size_t>(l.columns));
    const int row = static_cast<int>(i / static_cast<std::size_t>(l.columns));
    return {kMargin + kRowLabel + col * (l.cellW + kGap), kMargin + kTitle + kHeader + row * (l.cellH + kGap)};
}

} // namespace

View compareCellView(const CompareExperiment& ex, std::size_t i, int scale) {
    const int k = std::max(scale, 1);
    const Vec2<int> o = cellOrigin(layoutOf(ex), i);
    return View{{static_cast<float>(o.x * k), static_cast<float>(o.y * k)}, static_cast<float>(k)};
}

void drawCompareGrid(Canvas& canvas, const CompareExperiment& ex, int scale) {
    const int k = std::max(scale, 1);
    const float kf = static_cast<float>(k);
    const Layout l = layoutOf(ex);
    const CompareScene& scene = ex.def().scene;
    canvas.resetClip();
    canvas.clear(kBackground);

    const float stiffness = ex.def().stiffness;
    std::string head = "umirope compare   stiffness " + fmt("%.2f", stiffness);
    if (stiffness == 1.0f)
        head += " (rigid)";
    else if (stiffness == 0.2f)
        head += " (bouncy)";
    head += fmt("   frame %.0f", static_cast<double>(ex.frame())) +
            fmt("   set length %.1f px   gravity %.4f px/frame^2", scene.length(), scene.gravity.y);
    canvas.text(kMargin * k, kMargin * k, head, kInk, k);

    const int gridX = kMargin + kRowLabel;
    const int gridY = kMargin + kTitle + kHeader;
    for (int col = 0; col < l.columns; ++col) {
        const std::string name = title(metricName(ex.metrics()[static_cast<std::size_t>(col)]));
        const int x = gridX + col * (l.cellW + kGap);
        const int tw = Canvas::textWidth(name, k);
        canvas.text(x * k + (l.cellW * k - tw) / 2, (kMargin + kTitle) * k, name, kInk, k);
    }
    for (int row = 0; row < 2; ++row) {
        const int y = gridY + row * (l.cellH + kGap);
        canvas.text(kMargin * k, (y + l.sceneH / 2 - 4) * k, row == 0 ? "Free" : "Locked", kInk, k);
        canvas.text(kMargin * k, (y + l.sceneH / 2 + 6) * k, row == 0 ? "(A, B move)" : "(A fixed)", kDimInk, k);
    }

    std::vector<Vec2<float>> pts;
    for (std::size_t i = 0; i < ex.variantCount(); ++i) {
        const Vec2<int> origin = cellOrigin(l, i);
        const int x = origin.x, y = origin.y;
        const VariantStats& st = ex.stats(i);

        canvas.fillRect(x * k, y * k, l.sceneW * k, l.sceneH * k, kSceneBox);
        canvas.strokeRect(x * k - 1, y * k - 1, l.sceneW * k + 2, l.sceneH * k + 2, kBorder);
        canvas.setClip(x * k, y * k, l.sceneW * k, l.sceneH * k);
        const View view = compareCellView(ex, i, k);
        startMark(canvas, view.toCanvas(scene.endA), k);
        startMark(canvas, view.toCanvas(scene.endB), k);
        // Where the free ends went: the path shows each metric's shape of a swing.
        for (RopeEnd e : {RopeEnd::A, RopeEnd::B}) {
            if (ex.rope(i).end(e).held()) continue;
            ex.trail(i, e, pts);
            for (std::size_t p = 0; p + 1 < pts.size(); ++p)
                canvas.line(view.toCanvas(pts[p]), view.toCanvas(pts[p + 1]), kTrail, kf * 0.5f);
        }
        drawRope(canvas, ex.rope(i), view, RopeStyle{});
        const std::string cellName =
            title(metricName(st.metric)) + " / " + (st.ends == CompareEnds::Free ? "Free" : "Locked");
        canvas.text((x + 4) * k, (y + 4) * k, cellName, kDimInk, k);
        canvas.resetClip();

        // The live numbers under the scene.
        const int ny = (y + l.sceneH + 3) * k;
        const int lh = Canvas::kLineHeight * k;
        canvas.text(x * k, ny, fmt("set %.1f px   true length %.1f px", st.setLength, st.trueLength), kInk, k);
        canvas.text(x * k, ny + lh,
                    fmt("stretch now %+.2f %%   largest %+.2f %%", (st.trueLength / st.setLength - 1.0f) * 100.0f,
                        st.maxStretch * 100.0f),
                    kInk, k);
        std::string rest = fmt("KE %.1e px^2/f^2   ", st.kineticEnergy);
        rest += st.restFrame ? fmt("at rest since frame %.0f", static_cast<double>(*st.restFrame)) : "moving";
        canvas.text(x * k, ny + 2 * lh, rest, st.restFrame ? kInk : kDimInk, k);
    }

    // The key: what each mark means.
    const int ly = (gridY + 2 * l.cellH + kGap + 3) * k;
    const RopeStyle style;
    int lx = (kMargin + kRowLabel) * k;
    const float cy = static_cast<float>(ly) + 3.5f * kf;
    auto keyText = [&](const std::string& s) {
        canvas.text(lx, ly, s, kDimInk, k);
        lx += Canvas::textWidth(s, k) + 14 * k;
    };
    canvas.fillCircle({static_cast<float>(lx) + 3.0f * kf, cy}, style.endRadius * kf, style.freeEnd);
    lx += 10 * k;
    keyText("free end");
    canvas.fillRect(lx, static_cast<int>(cy) - 3 * k, 7 * k, 7 * k, style.lockedEnd);
    lx += 11 * k;
    keyText("locked end");
    canvas.fillCircle({static_cast<float>(lx) + 2.0f * kf, cy}, style.bendRadius * kf, style.bend);
    lx += 8 * k;
    keyText("pulley (bend)");
    canvas.line({static_cast<float>(lx), cy}, {static_cast<float>(lx + 14 * k), cy}, style.rope, kf);
    lx += 18 * k;
    keyText("awake segment");
    canvas.line({static_cast<float>(lx), cy}, {static_cast<float>(lx + 14 * k), cy}, style.asleep, kf);
    lx += 18 * k;
    keyText("inner (asleep) part");
    startMark(canvas, {static_cast<float>(lx) + 3.0f * kf, cy}, k);
    lx += 10 * k;
    keyText("start");
    canvas.line({static_cast<float>(lx), cy}, {static_cast<float>(lx + 14 * k), cy}, kTrail, kf * 0.5f);
    lx += 18 * k;
    keyText("path of a free end");
}

} // namespace umirope::render
