#include "umirope_game/game.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "umirope/belt.hpp"

namespace umirope::game {

namespace {

using V = Vec2<float>;

float lengthOf(V v) { return std::sqrt(v.x * v.x + v.y * v.y); }

float toward(float v, float target, float amount) {
    if (v < target) return std::min(v + amount, target);
    if (v > target) return std::max(v - amount, target);
    return v;
}

// True when the rectangle's open interior overlaps a solid tile.
bool boxOverlapsSolid(const TileMap& map, const Rect& r) {
    const float ts = static_cast<float>(map.tileSize());
    const int x0 = static_cast<int>(std::floor(r.x / ts)), x1 = static_cast<int>(std::ceil(r.right() / ts)) - 1;
    const int y0 = static_cast<int>(std::floor(r.y / ts)), y1 = static_cast<int>(std::ceil(r.bottom() / ts)) - 1;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (map.solid(x, y)) return true;
    return false;
}

struct RayHit {
    bool hit = false;
    float t = 0.0f;           // motion parameter in [0, 1] of the first contact
    bool faceX = false;       // entered through a face of constant x (else constant y)
    float face = 0.0f;        // px, that face's coordinate
    int platform = -1;        // the platform hit, or −1 for a tile
    bool diagonal = false;    // entered through a slope's diagonal face (then face is its line)
    bool diagonalSum = false; // that line is x + y = face (◢ ◤), else y − x = face (◣ ◥)
};

// The slab test's running interval of the motion from + t·d: where it has entered every slab so
// far (and through which face), and where it leaves the first.
struct Slabs {
    float enter = -1.0e30f, exit = 1.0e30f;
    int by = 0; // the face entered last: 0 constant x, 1 constant y, 2 a slope's diagonal
    float face = 0.0f;
    // Clips to lo < p + t·dv < hi; false when the motion runs outside the slab.
    bool clip(float p, float dv, float lo, float hi, int kind) {
        if (dv == 0.0f) return lo < p && p < hi;
        float a = (lo - p) / dv, b = (hi - p) / dv;
        const float fa = dv > 0.0f ? lo : hi;
        if (b < a) std::swap(a, b);
        if (a > enter) enter = a, by = kind, face = fa;
        exit = std::min(exit, b);
        return true;
    }
    RayHit hit() const {
        if (!(enter < exit) || !(exit > 0.0f) || !(enter <= 1.0f)) return {};
        RayHit h;
        h.hit = true;
        h.t = std::max(enter, 0.0f);
        h.faceX = by == 0;
        h.diagonal = by == 2;
        h.face = face;
        return h;
    }
};

// Where the motion from + t·d first enters the open box [x0, x1] × [y0, y1] (slab test).
RayHit rayBox(V from, V d, float x0, float y0, float x1, float y1) {
    Slabs s;
    if (!s.clip(from.x, d.x, x0, x1, 0) || !s.clip(from.y, d.y, y0, y1, 1)) return {};
    return s.hit();
}

// Where the motion from + t·d first enters the open interior of a slope tile's triangle: the
// box's slabs clipped by the diagonal's half-plane. A hit on the diagonal says so (diagonal,
// with the line: x + y = face for ◢ ◤, y − x = face for ◣ ◥).
RayHit rayTriangle(V from, V d, TileShape shape, float x0, float y0, float ts) {
    const float x1 = x0 + ts, y1 = y0 + ts;
    // The solid side of the diagonal as n·p < c: ◢ x + y > x0 + y1, ◤ x + y < x0 + y1,
    // ◣ y − x > y0 − x0, ◥ y − x < y0 − x0.
    const bool sum = shape == TileShape::SlopeBR || shape == TileShape::SlopeTL;
    const bool below = shape == TileShape::SlopeBR || shape == TileShape::SlopeBL;
    const float line = sum ? x0 + y1 : y0 - x0;
    const float sign = below ? -1.0f : 1.0f;
    const float nx = sign * (sum ? 1.0f : -1.0f), ny = sign;
    const float c = sign * line;
    Slabs s;
    if (!s.clip(from.x, d.x, x0, x1, 0) || !s.clip(from.y, d.y, y0, y1, 1)) return {};
    const float n0 = nx * from.x + ny * from.y, nd = nx * d.x + ny * d.y;
    if (nd == 0.0f) {
        if (!(n0 < c)) return {};
    } else {
        const float t = (c - n0) / nd;
        if (nd < 0.0f) {
            if (t > s.enter) s.enter = t, s.by = 2, s.face = line;
        } else {
            s.exit = std::min(s.exit, t);
        }
    }
    RayHit h = s.hit();
    h.diagonalSum = h.hit && sum;
    return h;
}

// The lure's flight against tiles and platforms: the first surface the motion touches.
RayHit castRay(const TileMap& map, const std::vector<Platform>& platforms, V from, V d) {
    RayHit best;
    const float ts = static_cast<float>(map.tileSize());
    const V to = from + d;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(from.x, to.x) / ts)) - 1);
    const int x1 = std::min(map.width() - 1, static_cast<int>(std::floor(std::max(from.x, to.x) / ts)) + 1);
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(from.y, to.y) / ts)) - 1);
    const int y1 = std::min(map.height() - 1, static_cast<int>(std::floor(std::max(from.y, to.y) / ts)) + 1);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const TileShape shape = map.shape(x, y);
            if (shape == TileShape::Empty) continue;
            const float fx = static_cast<float>(x) * ts, fy = static_cast<float>(y) * ts;
            RayHit h = shape == TileShape::Full ? rayBox(from, d, fx, fy, fx + ts, fy + ts)
                                                : rayTriangle(from, d, shape, fx, fy, ts);
            if (h.hit && (!best.hit || h.t < best.t)) best = h;
        }
    for (std::size_t i = 0; i < platforms.size(); ++i) {
        const Rect b = platforms[i].box();
        RayHit h = rayBox(from, d, b.x, b.y, b.right(), b.bottom());
        if (h.hit && (!best.hit || h.t < best.t)) {
            best = h;
            best.platform = static_cast<int>(i);
        }
    }
    return best;
}

constexpr float kTouch = 1.0e-2f; // px: how close counts as touching for platforms and rounding

bool floorSlope(TileShape s) { return s == TileShape::SlopeBR || s == TileShape::SlopeBL; }

// The surface of floor slope (cx, cy) at x (clamped into the tile), px: ◢ rises to the right
// from its bottom-left corner, ◣ falls to the right from its top-left corner.
float slopeSurface(TileShape s, int cx, int cy, float x, float ts) {
    const float u = std::clamp(x - static_cast<float>(cx) * ts, 0.0f, ts);
    return static_cast<float>(cy) * ts + (s == TileShape::SlopeBR ? ts - u : u);
}

} // namespace

namespace {
// Both ends of the line are held (the lure hooked, moved by its flight; the player's driven), so
// the world's gravity is never read and a rope's own step changes nothing; the game steps the
// world once a frame for its moving boxes (the platforms) and its belts.
World lineWorld(const TileMap& map) { return World::create(WorldDef<float>{{0.0f, 0.0f}}, map).value(); }
} // namespace

Game::Game(Level level, const Preset& preset)
    : level_(std::move(level)), preset_(preset), world_(lineWorld(level_.map)),
      hasSlopes_(level_.map.slopeCount() > 0) {}

const Rope* Game::rope() const { return rope_ ? world_.findRope(*rope_) : nullptr; }

void Game::releaseLine() {
    if (rope_) (void)world_.destroyRope(*rope_);
    rope_.reset();
}

Result<Game> Game::create(Level level, const Preset& preset) {
    const auto positive = [](float v) { return std::isfinite(v) && v > 0.0f; };
    if (!positive(preset.playerSize.x) || !positive(preset.playerSize.y))
        return Error{"preset: the player's size must be above 0 px"};
    if (!std::isfinite(preset.gravity) || !positive(preset.maxSpeed) || !positive(preset.castSpeed) ||
        !positive(preset.returnSpeed) || !positive(preset.maxLine) || !positive(preset.minLine) ||
        !(preset.minLine <= preset.maxLine) || !std::isfinite(preset.reelSpeed) || !std::isfinite(preset.ropeSpring) ||
        !std::isfinite(preset.ropeDamping) || !positive(preset.ropeBreakStretch) || preset.airFrictionPeriod < 1)
        return Error{
            "preset: speeds, line lengths and the break stretch must be finite and above 0 (minLine <= maxLine)"};
    if (preset.ropeSpring < 0.0f) return Error{"preset: ropeSpring must be at least 0 px/frame² per px of stretch"};
    Game g(std::move(level), preset);
    g.player_.position = {g.level_.start.x - preset.playerSize.x * 0.5f, g.level_.start.y - preset.playerSize.y};
    if (boxOverlapsSolid(g.level_.map, g.playerBox()))
        return Error{g.level_.name + ": the player start (" + std::to_string(g.level_.start.x) + ", " +
                     std::to_string(g.level_.start.y) + ") px puts the " + std::to_string(preset.playerSize.x) + "x" +
                     std::to_string(preset.playerSize.y) + " px box inside a solid tile"};
    for (const auto& def : g.level_.platforms) {
        Platform p;
        p.def = def;
        p.position = def.path.front();
        p.target = def.path.size() > 1 ? 1 : 0;
        // Each platform is a moving box of the line's world: the line wraps round it.
        auto box = g.world_.createBox(BoxDef<float>{p.position, def.size});
        if (!box)
            return Error{g.level_.name + ": platform " + std::to_string(g.platforms_.size()) + " at (" +
                         std::to_string(p.position.x) + ", " + std::to_string(p.position.y) +
                         ") px: " + box.error().message};
        g.boxes_.push_back(box.value());
        g.platforms_.push_back(std::move(p));
    }
    for (const auto& s : g.level_.stalks) g.stalks_.emplace_back(s);
    return g;
}

float Game::restLength() const { return rope_ && lure_.state == LureState::Hooked ? rope()->length() : 0.0f; }

float Game::stretch() const {
    if (!rope_ || lure_.state != LureState::Hooked) return 0.0f;
    return std::max(0.0f, rope()->currentLength() - rope()->length());
}

void Game::linePoints(std::vector<Vec2<float>>& out) const {
    out.clear();
    if (rope_)
        rope()->points(out);
    else if (lure_.state == LureState::Returning)
        out = returning_;
}

bool Game::sweep(Vec2<float>& pos, float d, bool xAxis, int* hitPlatform, bool slopes) const {
    if (hitPlatform) *hitPlatform = -1;
    if (d == 0.0f) return false;
    const TileMap& m = level_.map;
    const float ts = static_cast<float>(m.tileSize());
    const float w = preset_.playerSize.x, h = preset_.playerSize.y;
    // The box's span across the motion, shrunk a hair so a face it only touches does not count.
    const float lo = (xAxis ? pos.y : pos.x) + 1.0e-3f;
    // With slopes, a move along x skips the box's lowest half-width + |d| px (at 45° the feet's
    // corner may go that deep into the rising floor), under a tile so a full step still blocks.
    const float skip = slopes && xAxis ? std::min(w * 0.5f + std::fabs(d), ts - 1.0f) : 0.0f;
    const float hi = (xAxis ? pos.y + h - skip : pos.x + w) - 1.0e-3f;
    // With slopes, a floor slope blocks only a box moving up into its flat bottom.
    const auto blocks = [&](int cx, int cy) {
        const TileShape s = m.shape(cx, cy);
        if (!slopes || !floorSlope(s)) return s != TileShape::Empty;
        return !xAxis && d < 0.0f;
    };
    const int a0 = static_cast<int>(std::floor(lo / ts)), a1 = static_cast<int>(std::floor(hi / ts));
    const float lead = xAxis ? (d > 0.0f ? pos.x + w : pos.x) : (d > 0.0f ? pos.y + h : pos.y);
    float limit = lead + d;
    bool blocked = false;
    // The map's left, right and top edges are walls; below the bottom is the sea.
    const float wpx = static_cast<float>(m.width()) * ts;
    if (xAxis && d > 0.0f && limit > wpx) limit = std::max(lead, wpx), blocked = true;
    if (d < 0.0f && limit < 0.0f) limit = std::min(lead, 0.0f), blocked = true;
    auto lineSolid = [&](int c) {
        for (int a = a0; a <= a1; ++a)
            if (xAxis ? blocks(c, a) : blocks(a, c)) return true;
        return false;
    };
    const int count = xAxis ? m.width() : m.height();
    if (d > 0.0f) {
        const int first = std::max(-1, static_cast<int>(std::floor((lead - kTouch) / ts)));
        const int last = std::min(count, static_cast<int>(std::ceil(limit / ts)) - 1);
        for (int c = first; c <= last; ++c) {
            const float faceAt = static_cast<float>(c) * ts;
            if (faceAt < lead - kTouch) continue; // a line the box already straddles
            if (lineSolid(c)) {
                if (faceAt < limit) limit = std::max(faceAt, lead), blocked = true;
                break;
            }
        }
    } else {
        const int first = std::min(count, static_cast<int>(std::ceil((lead + kTouch) / ts)) - 1);
        const int last = std::max(-1, static_cast<int>(std::floor(limit / ts)));
        for (int c = first; c >= last; --c) {
            const float faceAt = static_cast<float>(c + 1) * ts;
            if (faceAt > lead + kTouch) continue;
            if (lineSolid(c)) {
                if (faceAt > limit) limit = std::min(faceAt, lead), blocked = true;
                break;
            }
        }
    }
    for (std::size_t i = 0; i < platforms_.size(); ++i) {
        const Rect b = platforms_[i].box();
        const float plo = xAxis ? b.y : b.x, phi = xAxis ? b.bottom() : b.right();
        if (!(plo < hi && lo < phi)) continue;
        if (d > 0.0f) {
            const float face = xAxis ? b.x : b.y;
            if (face >= lead - kTouch && face < limit) {
                limit = std::max(face, lead), blocked = true;
                if (hitPlatform) *hitPlatform = static_cast<int>(i);
            }
        } else {
            const float face = xAxis ? b.right() : b.bottom();
            if (face <= lead + kTouch && face > limit) {
                limit = std::min(face, lead), blocked = true;
                if (hitPlatform) *hitPlatform = static_cast<int>(i);
            }
        }
    }
    (xAxis ? pos.x : pos.y) += limit - lead;
    return blocked;
}

void Game::movePlatforms() {
    for (std::size_t i = 0; i < platforms_.size(); ++i) {
        Platform& p = platforms_[i];
        const V old = p.position;
        const auto n = p.def.path.size();
        float remaining = p.def.speed;
        for (int guard = 0; n > 1 && remaining > 0.0f && guard < 64; ++guard) {
            const V to = p.def.path[p.target];
            const V d = to - p.position;
            const float dist = lengthOf(d);
            if (dist > remaining) {
                p.position = p.position + d * (remaining / dist);
                break;
            }
            p.position = to;
            remaining -= dist;
            if (p.def.loop) {
                p.target = (p.target + 1) % n;
            } else {
                if ((p.direction > 0 && p.target + 1 >= n) || (p.direction < 0 && p.target == 0))
                    p.direction = -p.direction;
                p.target = p.direction > 0 ? p.target + 1 : p.target - 1;
            }
        }
        p.delta = p.position - old;
        if (p.delta.x == 0.0f && p.delta.y == 0.0f) continue;
        // Its box goes there when the world steps (stepWorld), carrying a lure hooked on it.
        (void)world_.moveBox(boxes_[i], p.position);
        // Carry a rider (swept: the tiles still stop the player).
        if (player_.grounded && player_.groundPlatform == static_cast<int>(i)) {
            sweep(player_.position, p.delta.x, true, nullptr);
            sweep(player_.position, p.delta.y, false, nullptr);
        }
        // Push the player out of the platform's way.
        const Rect box = playerBox();
        const Rect pb = p.box();
        if (box.x < pb.right() - kTouch && pb.x + kTouch < box.right() && box.y < pb.bottom() - kTouch &&
            pb.y + kTouch < box.bottom()) {
            const float up = pb.y - box.bottom(), down = pb.bottom() - box.y;
            const float left = pb.x - box.right(), right = pb.right() - box.x;
            float dy = p.delta.y < 0.0f ? up : (p.delta.y > 0.0f ? down : 0.0f);
            float dx = p.delta.x < 0.0f ? left : (p.delta.x > 0.0f ? right : 0.0f);
            if (dy == 0.0f && dx == 0.0f) continue;
            const bool useY = dx == 0.0f || (dy != 0.0f && std::fabs(dy) <= std::fabs(dx));
            if (useY) {
                sweep(player_.position, dy, false, nullptr);
                if (dy < 0.0f) {
                    player_.grounded = true;
                    player_.groundPlatform = static_cast<int>(i);
                    player_.velocity.y = std::min(player_.velocity.y, 0.0f);
                }
            } else {
                sweep(player_.position, dx, true, nullptr);
            }
        }
    }
}

void Game::applyControls(Input in, bool jumpPressed) {
    const Preset& k = preset_;
    Player& pl = player_;
    const int dir = (in.has(kRight) ? 1 : 0) - (in.has(kLeft) ? 1 : 0);
    if (dir != 0) pl.facing = dir;
    const float fdir = static_cast<float>(dir);
    if (pl.grounded) {
        if (dir != 0 && pl.velocity.x * fdir < k.walkSpeed) {
            pl.velocity.x += fdir * (pl.velocity.x == 0.0f ? k.walkAccelFromRest : k.walkAccel);
            if (pl.velocity.x * fdir > k.walkSpeed) pl.velocity.x = fdir * k.walkSpeed;
        }
        const bool walking = dir != 0 && std::fabs(pl.velocity.x) <= k.walkSpeed;
        if (!walking) {
            const float f =
                (dir == 0 && in.has(kDown) && lure_.state != LureState::Hooked) ? k.crouchFriction : k.groundFriction;
            pl.velocity.x = toward(pl.velocity.x, 0.0f, f);
        }
        if (jumpPressed) {
            pl.velocity.y = -k.jumpSpeed;
            pl.grounded = false;
            pl.groundPlatform = -1;
        }
    } else {
        if (dir != 0) {
            if (lure_.state == LureState::Hooked && stretch() > 0.0f) {
                pl.velocity.x += fdir * k.swingAccel; // pumping the swing
            } else if (pl.velocity.x * fdir < k.walkSpeed) {
                pl.velocity.x += fdir * k.airAccel;
                if (pl.velocity.x * fdir > k.walkSpeed) pl.velocity.x = fdir * k.walkSpeed;
            }
        }
        if (stats_.frames % static_cast<std::uint64_t>(k.airFrictionPeriod) == 0)
            pl.velocity.x = toward(pl.velocity.x, 0.0f, k.airFriction);
    }
    pl.velocity.y += k.gravity;
}

void Game::applyRopeTension() {
    if (!rope_ || lure_.state != LureState::Hooked) return;
    // The line's pull toward the last bend (or the hook): the preset's spring was checked.
    const RopePull<float> pull = world_.pull(*rope_, RopeEnd::B, preset_.ropeSpring).value();
    const float s = pull.stretch;
    if (s > preset_.ropeBreakStretch) {
        ++stats_.snaps;
        snaps_.push_back(Snap{stats_.frames + 1, "overstretched", rope()->endB().position, -1});
        dropLine();
        return;
    }
    if (!(s > 0.0f)) return;
    const V dir = pull.direction;
    if (dir == V{}) return; // the player on the pivot: no direction to pull in
    V& v = player_.velocity;
    v = v + pull.pull;
    const float outward = -dot(v, dir);
    if (outward > 0.0f) v = v + dir * (outward * preset_.ropeDamping);
}

float Game::beltUnderFeet() const {
    const TileMap& m = level_.map;
    if (m.beltCount() == 0 || !player_.grounded || player_.groundPlatform >= 0) return 0.0f;
    const float ts = static_cast<float>(m.tileSize());
    const Rect box = playerBox();
    // The tile line the feet stand on (the sweep leaves them on it to within rounding).
    const float line = std::round(box.bottom() / ts) * ts;
    if (!(std::fabs(box.bottom() - line) < kTouch)) return 0.0f;
    // The belt under the feet' centre, else under either bottom corner.
    for (const float x : {box.x + box.w * 0.5f, box.x + kTouch, box.right() - kTouch})
        if (const auto on = beltUnder(m, V{x, line})) return on->speed;
    return 0.0f;
}

bool Game::slopeNear() const {
    const TileMap& m = level_.map;
    const float ts = static_cast<float>(m.tileSize());
    const Rect b = playerBox();
    const V v = player_.velocity;
    const int x0 = static_cast<int>(std::floor((b.x - std::fabs(v.x)) / ts)) - 1;
    const int x1 = static_cast<int>(std::floor((b.right() + std::fabs(v.x)) / ts)) + 1;
    const int y0 = static_cast<int>(std::floor((b.y - std::fabs(v.y)) / ts)) - 1;
    const int y1 = static_cast<int>(std::floor((b.bottom() + std::fabs(v.y)) / ts)) + 1;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const TileShape s = m.shape(x, y);
            if (s != TileShape::Empty && s != TileShape::Full) return true;
        }
    return false;
}

bool Game::settleFeet(float reach) {
    const TileMap& m = level_.map;
    const float ts = static_cast<float>(m.tileSize());
    const V foot{player_.position.x + preset_.playerSize.x * 0.5f, player_.position.y + preset_.playerSize.y};
    const int cx = static_cast<int>(std::floor(foot.x / ts));
    float best = foot.y;
    for (int cy = static_cast<int>(std::floor((foot.y - reach) / ts)); cy <= static_cast<int>(std::floor(foot.y / ts));
         ++cy) {
        // A floor slope's surface, or the top of a full tile the feet walked into off a slope
        // (the move along x ignores the box's lowest kStepUp px).
        const TileShape s = m.shape(cx, cy);
        if (s == TileShape::Empty) continue;
        const float surface = floorSlope(s) ? slopeSurface(s, cx, cy, foot.x, ts) : static_cast<float>(cy) * ts;
        if (surface < best && foot.y - surface <= reach) best = surface;
    }
    if (!(best < foot.y)) return false;
    player_.position.y = best - preset_.playerSize.y;
    return true;
}

bool Game::followFloorDown(float reach, bool held) {
    const TileMap& m = level_.map;
    const float ts = static_cast<float>(m.tileSize());
    const V foot{player_.position.x + preset_.playerSize.x * 0.5f, player_.position.y + preset_.playerSize.y};
    const int cx = static_cast<int>(std::floor(foot.x / ts));
    // The first surface under the feet in their column: a floor slope's or a tile's top.
    for (int cy = static_cast<int>(std::floor(foot.y / ts)); cy <= static_cast<int>(std::floor((foot.y + reach) / ts));
         ++cy) {
        const TileShape s = m.shape(cx, cy);
        if (s == TileShape::Empty) continue;
        const float top = floorSlope(s) ? slopeSurface(s, cx, cy, foot.x, ts) : static_cast<float>(cy) * ts;
        if (top < foot.y) continue; // the feet are beside it (a slope's lower part)
        if (top > foot.y + reach) return false;
        if (floorSlope(s) && (held || top - foot.y <= preset_.playerSize.x * 0.5f)) {
            // Held up by a tile beside the feet (the edge of a plateau over the slope's top, the
            // joint of two slopes): the feet go down onto the slope, the box's lowest part over
            // that tile's edge.
            player_.position.y = top - preset_.playerSize.y;
            return true;
        }
        if (held) return false;
        // Down through the tiles (a full tile beside the feet may stop the box first).
        sweep(player_.position, top - foot.y, false, nullptr, true);
        return true;
    }
    return false;
}

void Game::stepWorld() {
    // The boxes move (a lure hooked on a platform's face is carried: a hooked end on a box's
    // face), then a hooked end on a belt's top is carried along it (the lure; the player's end is
    // driven, which neither carries); both ends are held, so the rope's step is a no-op. A cut
    // comes as an event with its reason.
    world_.step();
    if (!rope_) return;
    const auto& events = world_.events();
    const auto cut = std::find_if(events.begin(), events.end(), [&](const RopeEvent<float>& e) {
        return e.kind == EventKind::Cut && e.rope == *rope_;
    });
    if (cut != events.end()) {
        // A platform trapped the line (docs/wrapping.md, "Traps"): the world cut it. The line snaps.
        const auto box = std::find(boxes_.begin(), boxes_.end(), cut->box);
        const int platform = box == boxes_.end() ? -1 : static_cast<int>(box - boxes_.begin());
        snaps_.push_back(Snap{stats_.frames + 1, describe(cut->reason), cut->point, platform});
        rope_.reset();
        ++stats_.snaps;
        ++stats_.cuts;
        dropLine();
        return;
    }
    lure_.position = rope()->endA().position;
}

void Game::movePlayer() {
    Player& pl = player_;
    const float cap = preset_.maxSpeed;
    pl.velocity.x = std::clamp(pl.velocity.x, -cap, cap);
    pl.velocity.y = std::clamp(pl.velocity.y, -cap, cap);
    const bool wasGrounded = pl.grounded;
    // A belt under the feet adds its speed to the ground motion (not to the velocity).
    const float belt = beltUnderFeet();
    // Near a slope the feet follow the surface; elsewhere the box moves as it always has.
    const bool slopes = hasSlopes_ && slopeNear();
    int hit = -1;
    if (sweep(pl.position, belt != 0.0f ? pl.velocity.x + belt : pl.velocity.x, true, &hit, slopes))
        pl.velocity.x = 0.0f;
    const V mid = playerAnchor();
    const float vy = pl.velocity.y;
    bool blockedY = sweep(pl.position, pl.velocity.y, false, &hit, slopes);
    bool onSlope = false;
    if (slopes) {
        // The feet may not sink into a floor slope: lift them onto its surface (walking uphill
        // lifts by the step; landing, by the fall).
        const float reach = preset_.playerSize.x * 0.5f + std::fabs(pl.velocity.x + belt) + std::max(vy, 0.0f);
        onSlope = settleFeet(reach) && vy >= 0.0f;
        // Walking downhill keeps the feet on the floor, also off a plateau's edge onto the slope.
        if (!onSlope && (blockedY || wasGrounded) && vy >= 0.0f) onSlope = followFloorDown(reach + kTouch, blockedY);
        if (onSlope) blockedY = true, hit = -1;
    }
    if (blockedY && (pl.velocity.y > 0.0f || onSlope)) {
        pl.grounded = true;
        pl.groundPlatform = hit;
    } else {
        pl.grounded = false;
        pl.groundPlatform = -1;
    }
    if (blockedY) pl.velocity.y = 0.0f;
    // Walking off a ledge starts the fall at walkOffSpeed (a jump or a pull by the line does not).
    if (wasGrounded && !pl.grounded && pl.velocity.y > 0.0f && lure_.state != LureState::Hooked)
        pl.velocity.y = std::max(pl.velocity.y, preset_.walkOffSpeed);
    // Rope end B follows the box's centre along the same two legs, so it stays in open space.
    if (rope_) {
        (void)world_.driveEnd(*rope_, RopeEnd::B, mid);
        (void)world_.driveEnd(*rope_, RopeEnd::B, playerAnchor());
    }
}

void Game::startCast() {
    if (lure_.state != LureState::Idle) return;
    RopeDef<float> def;
    def.endA = def.endB = playerAnchor();
    def.length = preset_.maxLine;
    def.kindA = EndKind::Hooked; // the lure, carried by the platform it hangs on
    def.kindB = EndKind::Driven; // the player's hand: the game moves it
    def.mode = RopeMode::Rope;
    auto made = world_.createRope(def);
    if (!made) return;
    rope_ = made.value();
    lure_.state = LureState::Flying;
    lure_.position = def.endA;
    lure_.platform = -1;
    ++stats_.casts;
}

void Game::startReturn() {
    returning_.clear();
    if (rope_) rope()->points(returning_);
    releaseLine();
    lure_.state = LureState::Returning;
    ++stats_.misses;
}

void Game::dropLine() {
    releaseLine();
    returning_.clear();
    lure_.state = LureState::Idle;
    lure_.platform = -1;
}

void Game::updateLure(Input in, bool castPressed) {
    if (castPressed && lure_.state == LureState::Idle) {
        const int dx = (in.has(kRight) ? 1 : 0) - (in.has(kLeft) ? 1 : 0);
        const int dy = (in.has(kDown) ? 1 : 0) - (in.has(kUp) ? 1 : 0);
        V d = dx == 0 && dy == 0 ? V{static_cast<float>(player_.facing), -1.0f}
                                 : V{static_cast<float>(dx), static_cast<float>(dy)};
        lure_.direction = d * (1.0f / lengthOf(d));
        startCast();
    }
    if (lure_.state == LureState::Flying && rope_) {
        const V step = lure_.direction * preset_.castSpeed;
        const RayHit hit = castRay(level_.map, platforms_, lure_.position, step);
        V target = lure_.position + step;
        if (hit.hit) {
            target = lure_.position + step * hit.t;
            if (hit.diagonal) // on the slope's diagonal, as nearly as floats can say
                target.y = hit.diagonalSum ? hit.face - target.x : hit.face + target.x;
            else
                (hit.faceX ? target.x : target.y) = hit.face; // exactly on the face it touched
        }
        auto at = world_.driveEnd(*rope_, RopeEnd::A, target);
        if (!at) {
            startReturn();
            return;
        }
        lure_.position = at.value().stopped;
        const V miss = lure_.position - target;
        const bool stopped = lengthOf(miss) > 1.0e-3f; // the rope code stopped it on a face
        if (hit.hit || stopped) {
            lure_.state = LureState::Hooked;
            lure_.platform = hit.hit && !stopped ? hit.platform : -1;
            if (lure_.platform >= 0)
                lure_.offset = lure_.position - platforms_[static_cast<std::size_t>(lure_.platform)].position;
            const float len = rope()->currentLength();
            (void)world_.setLength(*rope_, std::clamp(len, preset_.minLine, preset_.maxLine));
            ++stats_.hooks;
        } else if (rope()->currentLength() >= preset_.maxLine) {
            startReturn();
        }
    } else if (lure_.state == LureState::Returning) {
        if (returning_.empty()) returning_.push_back(lure_.position);
        returning_.push_back(playerAnchor());
        if (returning_.size() >= 2) returning_.erase(returning_.end() - 2); // the old player point
        float remaining = preset_.returnSpeed;
        while (remaining > 0.0f && returning_.size() >= 2) {
            const V d = returning_[1] - returning_[0];
            const float seg = lengthOf(d);
            if (seg <= remaining) {
                returning_.erase(returning_.begin());
                remaining -= seg;
            } else {
                returning_[0] = returning_[0] + d * (remaining / seg);
                remaining = 0.0f;
            }
        }
        if (returning_.size() < 2) {
            returning_.clear();
            lure_.state = LureState::Idle;
        } else {
            lure_.position = returning_.front();
        }
    }
}

void Game::respawn() {
    dropLine();
    player_ = Player{};
    player_.position = {level_.start.x - preset_.playerSize.x * 0.5f, level_.start.y - preset_.playerSize.y};
    ++stats_.falls;
}

void Game::step(Input in) {
    const bool jumpPressed = in.has(kJump) && !previous_.has(kJump);
    const bool castPressed = in.has(kCast) && !previous_.has(kCast);
    previous_ = in;

    movePlatforms();
    stepWorld();
    if (in.has(kRelease) && (lure_.state == LureState::Hooked || lure_.state == LureState::Flying)) {
        ++stats_.releases;
        dropLine();
    }
    if (rope_ && lure_.state == LureState::Hooked) {
        if (in.has(kUp))
            (void)world_.reel(*rope_, preset_.reelSpeed, preset_.minLine);
        else if (in.has(kDown))
            (void)world_.setLength(*rope_, std::min(preset_.maxLine, rope()->length() + preset_.reelSpeed));
    }
    applyControls(in, jumpPressed);
    applyRopeTension();
    movePlayer();
    updateLure(in, castPressed);

    const Rect body = playerBox();
    linePoints(scratch_);
    for (auto& s : stalks_) s.step(body, scratch_);

    ++stats_.frames;
    if (player_.position.y > static_cast<float>(level_.map.height() * level_.map.tileSize())) respawn();
    if (goalFrame_ < 0 && playerBox().overlaps(level_.goal)) goalFrame_ = static_cast<long long>(stats_.frames);
}

} // namespace umirope::game
