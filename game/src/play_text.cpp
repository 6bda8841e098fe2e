#include "umirope_game/play_text.hpp"

#include <cstdio>

namespace umirope::game {

namespace {

std::string fmt(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(v));
    return buf;
}

template <class... A>
std::string format(const char* f, A... args) {
    char buf[256];
    std::snprintf(buf, sizeof buf, f, args...);
    return buf;
}

std::string playerLine(const Game& g) {
    const auto& p = g.player();
    const auto box = g.playerBox();
    return "player   x " + fmt(p.position.x) + " y " + fmt(p.position.y) + " px (feet " + fmt(box.x + box.w * 0.5f) +
           "," + fmt(box.bottom()) + ") v " + fmt(p.velocity.x) + "," + fmt(p.velocity.y) + " px/frame " +
           (p.grounded ? "grounded" : "in the air") + "\n";
}

std::string lureLine(const Lure& lure) {
    std::string out = std::string("lure     ") + lureName(lure.state);
    if (lure.state != LureState::Idle)
        out += " at " + fmt(lure.position.x) + "," + fmt(lure.position.y) + " px" +
               (lure.state == LureState::Hooked ? (lure.platform >= 0 ? " on a platform" : " on a tile") : "");
    return out + "\n";
}

std::string countsLines(const Game& g, const LineTally& line) {
    std::string out = format("line     %llu wraps, %llu unwraps, at most %zu bends",
                             static_cast<unsigned long long>(line.totalWraps()),
                             static_cast<unsigned long long>(line.totalUnwraps()), line.maxBends);
    if (line.maxBendsFrame >= 0) out += format(" (first on frame %lld)", line.maxBendsFrame);
    out += "\n";
    if (g.goalReached())
        out += format("goal     reached at frame %lld\n", g.goalFrame());
    else
        out += "goal     not reached\n";
    const auto& st = g.stats();
    out += format("stats    casts %llu hooks %llu misses %llu releases %llu snaps %llu falls %llu\n",
                  static_cast<unsigned long long>(st.casts), static_cast<unsigned long long>(st.hooks),
                  static_cast<unsigned long long>(st.misses), static_cast<unsigned long long>(st.releases),
                  static_cast<unsigned long long>(st.snaps), static_cast<unsigned long long>(st.falls));
    return out;
}

} // namespace

const char* lureName(LureState s) {
    switch (s) {
    case LureState::Idle:
        return "idle";
    case LureState::Flying:
        return "flying";
    case LureState::Returning:
        return "returning";
    case LureState::Hooked:
        return "hooked";
    }
    return "?";
}

void LineTally::see(const Game& g) {
    if (g.stats().casts != casts) { // a new cast is a new rope
        wraps += castWraps;
        unwraps += castUnwraps;
        castWraps = castUnwraps = 0;
        casts = g.stats().casts;
    }
    if (const Rope* r = g.rope()) {
        castWraps = r->stats().wraps;
        castUnwraps = r->stats().unwraps;
        if (r->bends().size() > maxBends) {
            maxBends = r->bends().size();
            maxBendsFrame = static_cast<long long>(g.frame());
        }
    }
}

std::string stateLine(const Game& g) {
    const auto& p = g.player();
    std::string s = "frame " + std::to_string(g.frame()) + " player " + fmt(p.position.x) + "," + fmt(p.position.y) +
                    " v " + fmt(p.velocity.x) + "," + fmt(p.velocity.y) + (p.grounded ? " grounded" : " air") +
                    " lure " + lureName(g.lure().state);
    if (const Rope* r = g.rope())
        s += " length " + fmt(r->currentLength()) + " rest " + fmt(g.restLength()) + " bends " +
             std::to_string(r->bends().size());
    return s;
}

std::string summaryText(const Game& g, const LineTally& line) {
    std::string out = playerLine(g) + lureLine(g.lure());
    if (const Rope* r = g.rope())
        out += "rope     length " + fmt(r->currentLength()) + " rest " + fmt(g.restLength()) + " stretch " +
               fmt(g.stretch()) + " px, bends " + std::to_string(r->bends().size()) + "\n";
    else
        out += "rope     none\n";
    return out + countsLines(g, line);
}

} // namespace umirope::game
