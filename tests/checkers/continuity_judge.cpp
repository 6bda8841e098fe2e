// The continuity judge's exact core (continuity_judge.hpp): punctures, words of crossings with
// the rays cast up from them, and the events of a straight simultaneous motion, in GMP rationals.
#include "checkers/continuity_judge.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <map>
#include <utility>

namespace umirope::continuity {

namespace {

int sgnq(const mpq_class& v) { return sgn(v); }

std::string qText(const mpq_class& v) { return std::to_string(v.get_d()); }
// Appended piece by piece: g++ 12 warns (-Wrestrict, falsely) on "(" + std::string at -O3.
std::string pText(const QPoint& p) {
    std::string out = "(";
    out.append(qText(p.x)).append(", ").append(qText(p.y)).append(")");
    return out;
}
std::string lineText(const std::vector<QPoint>& line) {
    std::string out;
    for (const QPoint& p : line) out.append(pText(p)).append(" ");
    return out;
}

void pushReduced(Word& w, int letter) {
    if (!w.empty() && w.back() == -letter)
        w.pop_back();
    else
        w.push_back(letter);
}

Word reduced(const Word& w) {
    Word out;
    for (int l : w) pushReduced(out, l);
    return out;
}

int letterOf(int id, int sign) { return sign > 0 ? id + 1 : -(id + 1); }

// A point strictly inside the solid part of a tile of shape s at (cx, cy), off the dyadic
// rationals by e (a small odd-denominator offset): near the right-angle corner of a slope.
QPoint insideTile(TileShape s, int cx, int cy, int size, const mpq_class& e) {
    mpq_class fx(1, 2), fy(1, 2);
    if (s == TileShape::SlopeBR) fx = fy = mpq_class(3, 4);
    if (s == TileShape::SlopeBL) fx = mpq_class(1, 4), fy = mpq_class(3, 4);
    if (s == TileShape::SlopeTR) fx = mpq_class(3, 4), fy = mpq_class(1, 4);
    if (s == TileShape::SlopeTL) fx = fy = mpq_class(1, 4);
    return {mpq_class(size) * (cx + fx + e), mpq_class(size) * (cy + fy + e / 2)};
}

// One event of the motion: at time t, either target's letter is conjugated by other's (sign s:
// target ↦ other^s target other^-s), or a letter is appended (end B) or prepended (end A).
struct Event {
    enum Kind { Conjugate, AppendB, PrependA } kind = Conjugate;
    mpq_class t;
    int target = 0; // puncture id conjugated (Conjugate)
    int other = 0;  // the puncture whose ray is crossed
    int sign = 0;
    int pointA = 0, pointB = 0; // the two marked points involved, for simultaneity checks
};

// A marked point in straight motion from p0 to p1 over the step (t in [0, 1]).
struct Track {
    int id = 0; // puncture id, or −1 for end A, −2 for end B
    QPoint p0, p1;
    bool moves() const { return p0.x != p1.x || p0.y != p1.y; }
};

// The event between puncture p and marked point q (a puncture or an end), if any; problem when
// the case is degenerate (aligned at an instant observed, or the two meet).
std::optional<Event> eventBetween(const Track& p, const Track& q, std::string& problem) {
    const mpq_class r0x = q.p0.x - p.p0.x, r1x = q.p1.x - p.p1.x;
    const mpq_class r0y = q.p0.y - p.p0.y, r1y = q.p1.y - p.p1.y;
    const std::string names = "points " + std::to_string(p.id) + " and " + std::to_string(q.id);
    if (r0x == 0 || r1x == 0) {
        problem = "degenerate: " + names + " on one vertical line at an observed instant";
        return std::nullopt;
    }
    if (sgnq(r0x) == sgnq(r1x)) return std::nullopt;
    Event e;
    e.t = r0x / (r0x - r1x);
    const mpq_class ry = r0y + e.t * (r1y - r0y);
    const int right = sgnq(r1x - r0x); // q's motion across the vertical through p
    e.pointA = p.id;
    e.pointB = q.id;
    if (ry == 0) {
        problem = (q.id < 0 ? "an end passes through the puncture of solid " + std::to_string(p.id)
                            : "degenerate: the punctures of solids " + std::to_string(p.id) + " and " +
                                  std::to_string(q.id) + " meet") +
                  " at t = " + qText(e.t);
        return std::nullopt;
    }
    if (ry < 0) { // q above p: q crosses p's ray
        if (q.id == -2) return Event{Event::AppendB, e.t, 0, p.id, right, p.id, q.id};
        if (q.id == -1) return Event{Event::PrependA, e.t, 0, p.id, -right, p.id, q.id};
        return Event{Event::Conjugate, e.t, q.id, p.id, right, p.id, q.id};
    }
    if (q.id < 0) return std::nullopt;                                   // an end has no ray
    return Event{Event::Conjugate, e.t, p.id, q.id, -right, p.id, q.id}; // p crosses q's ray
}

Word conjugated(const Word& w, int target, int other, int sign) {
    Word out;
    for (int l : w) {
        if (l != target + 1 && l != -(target + 1)) {
            pushReduced(out, l);
            continue;
        }
        pushReduced(out, letterOf(other, sign));
        pushReduced(out, l);
        pushReduced(out, letterOf(other, -sign));
    }
    return out;
}

} // namespace

QPoint exact(Vec2<float> v) { return {mpq_class(static_cast<double>(v.x)), mpq_class(static_cast<double>(v.y))}; }
QPoint exact(Vec2<Fixed> v) { return {mpq_class(v.x.raw(), 65536), mpq_class(v.y.raw(), 65536)}; }

std::string wordText(const Word& w) {
    if (w.empty()) return "(empty)";
    std::string out;
    for (std::size_t i = 0; i < w.size(); ++i)
        out += (i ? " P" : "P") + std::to_string(std::abs(w[i]) - 1) + (w[i] < 0 ? "^-1" : "");
    return out;
}

Judge::Judge(const TileMap& map) {
    // 4-connected components of solid tiles, flood-filled in row-major order.
    const int w = map.width(), h = map.height();
    std::vector<int> comp(static_cast<std::size_t>(w) * h, -1);
    std::vector<std::pair<int, int>> first, stack;
    for (int cy = 0; cy < h; ++cy)
        for (int cx = 0; cx < w; ++cx) {
            if (!map.solid(cx, cy) || comp[cy * w + cx] >= 0) continue;
            const int c = static_cast<int>(first.size());
            first.push_back({cx, cy});
            stack.assign(1, {cx, cy});
            comp[cy * w + cx] = c;
            while (!stack.empty()) {
                const auto [x, y] = stack.back();
                stack.pop_back();
                const std::array<std::pair<int, int>, 4> next{{{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}}};
                for (const auto& [nx, ny] : next)
                    if (nx >= 0 && ny >= 0 && nx < w && ny < h && map.solid(nx, ny) && comp[ny * w + nx] < 0) {
                        comp[ny * w + nx] = c;
                        stack.push_back({nx, ny});
                    }
            }
        }
    // Offsets with denominator 1009·(n+1): distinct x in one column, never dyadic.
    const long n = static_cast<long>(first.size());
    for (long c = 0; c < n; ++c) {
        const mpq_class e(c + 1, 1009 * 16 * (n + 1));
        const auto [cx, cy] = first[static_cast<std::size_t>(c)];
        tiles_.push_back({static_cast<int>(c), insideTile(map.shape(cx, cy), cx, cy, map.tileSize(), e)});
    }
}

Puncture Judge::boxPuncture(int key, const QPoint& lo, const QPoint& hi) const {
    // Fractions 1/2 + (key + 1)/(1013·16) of the width, 1/2 − the same over 2 of the height.
    const mpq_class e(key + 1, 1013 * 16);
    const mpq_class fx = mpq_class(1, 2) + e, fy = mpq_class(1, 2) - e / 2;
    return {static_cast<int>(tiles_.size()) + key, {lo.x + (hi.x - lo.x) * fx, lo.y + (hi.y - lo.y) * fy}};
}

Word Judge::word(const std::vector<QPoint>& line, const std::vector<Puncture>& punctures, std::string& problem) const {
    Word w;
    std::vector<std::pair<mpq_class, int>> hits;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const QPoint &u = line[i], &v = line[i + 1];
        hits.clear();
        for (const Puncture& p : punctures) {
            const mpq_class du = u.x - p.at.x, dv = v.x - p.at.x;
            if (du == 0 || dv == 0) {
                problem = "degenerate: a vertex of the line on the vertical through solid " + std::to_string(p.id);
                return {};
            }
            if (sgnq(du) == sgnq(dv)) continue;
            const mpq_class lambda = (p.at.x - u.x) / (v.x - u.x);
            const mpq_class y = u.y + lambda * (v.y - u.y);
            if (y == p.at.y) {
                problem =
                    "segment " + std::to_string(i) + " passes through the puncture of solid " + std::to_string(p.id);
                return {};
            }
            if (y < p.at.y) hits.push_back({lambda, letterOf(p.id, sgnq(v.x - u.x))});
        }
        std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (const auto& h : hits) pushReduced(w, h.second);
    }
    return w;
}

Word Judge::carry(const Observation& before, const Observation& after, std::string& problem) const {
    // The marked points: tiles (still), boxes seen both times (a box destroyed is forgotten, a
    // box created starts where it is), the ends.
    std::vector<Track> tracks;
    for (const Puncture& p : tiles_) tracks.push_back({p.id, p.at, p.at});
    std::map<int, QPoint> was;
    for (const Puncture& p : before.boxes) was[p.id] = p.at;
    std::vector<Puncture> start = tiles_;
    for (const Puncture& p : after.boxes) {
        const auto it = was.find(p.id);
        const QPoint from = it == was.end() ? p.at : it->second;
        tracks.push_back({p.id, from, p.at});
        start.push_back({p.id, from});
    }
    Word w = word(before.line, start, problem);
    if (!problem.empty()) return {};
    const std::size_t solids = tracks.size();
    tracks.push_back({-1, before.line.front(), after.line.front()});
    tracks.push_back({-2, before.line.back(), after.line.back()});
    std::vector<Event> events;
    for (std::size_t i = 0; i < solids; ++i)
        for (std::size_t j = i + 1; j < tracks.size(); ++j) {
            if (!tracks[i].moves() && !tracks[j].moves()) continue;
            if (auto e = eventBetween(tracks[i], tracks[j], problem)) events.push_back(*e);
            if (!problem.empty()) return {};
        }
    std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
    for (std::size_t i = 0; i + 1 < events.size(); ++i) {
        const Event &a = events[i], &b = events[i + 1];
        if (a.t == b.t &&
            (a.pointA == b.pointA || a.pointA == b.pointB || a.pointB == b.pointA || a.pointB == b.pointB)) {
            problem = "degenerate: two events of one point at t = " + qText(a.t);
            return {};
        }
    }
    for (const Event& e : events) {
        if (e.kind == Event::Conjugate) w = conjugated(w, e.target, e.other, e.sign);
        if (e.kind == Event::AppendB) pushReduced(w, letterOf(e.other, e.sign));
        if (e.kind == Event::PrependA)
            w = reduced([&] {
                Word p{letterOf(e.other, e.sign)};
                p.insert(p.end(), w.begin(), w.end());
                return p;
            }());
    }
    return w;
}

std::string Judge::compare(const Observation& before, const Observation& after) const {
    if (!after.alive || !before.alive) return "";
    std::string problem;
    const Word carried = carry(before, after, problem);
    if (!problem.empty()) return "before " + lineText(before.line) + ": " + problem;
    std::vector<Puncture> now = tiles_;
    now.insert(now.end(), after.boxes.begin(), after.boxes.end());
    const Word got = word(after.line, now, problem);
    if (!problem.empty()) return "after " + lineText(after.line) + ": " + problem;
    if (got == carried) return "";
    return "the line changed its way round a solid: the motion carries " + wordText(carried) + ", the line has " +
           wordText(got) + "; before " + lineText(before.line) + "; after " + lineText(after.line);
}

} // namespace umirope::continuity
