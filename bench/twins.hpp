#pragma once
// The shared scene (scene.hpp) built three ways: umirope, a Box2D chain of boxes and joints, and
// Box2D's b2Rope. Each can step, and each can hand its ropes' polylines (px) to the checker.

#include <box2d/b2_rope.h>
#include <box2d/box2d.h>

#include <memory>
#include <optional>
#include <vector>

#include "scene.hpp"
#include "umirope/bend_ring.hpp"
#include "umirope/reciprocal.hpp"
#include "umirope/world.hpp"

namespace bench {

// ---------------------------------------------------------------------------------------------
// umirope: one wrapping rope per hook, rigid (stiffness 1), end A locked on the hook.
template <class T, class BendStore = std::deque<umirope::Bend<T>>>
struct UmiropeScene {
    using World = umirope::BasicWorld<T, BendStore>;
    using S = umirope::ScalarTraits<T>;
    std::optional<World> world;

    UmiropeScene(const SharedLayout& layout, umirope::Metric metric, umirope::Divide divide = umirope::Divide::Exact) {
        umirope::WorldDef<T> wd;
        wd.gravity = {S::fromInt(0), S::fromFloat(kGravity)};
        world.emplace(World::create(wd, layout.map).value());
        for (const auto& h : layout.hooks) {
            umirope::RopeDef<T> def;
            def.endA = {S::fromFloat(h.x), S::fromFloat(h.y)};
            def.endB = {S::fromFloat(h.x + kRopeLength), S::fromFloat(h.y)};
            def.length = S::fromFloat(kRopeLength);
            def.stiffness = S::fromInt(1);
            def.metric = metric;
            def.divide = divide;
            def.kindA = umirope::EndKind::Hooked;
            auto made = world->createRope(def);
            if (!made) throw std::runtime_error("shared scene: " + made.error().message);
        }
    }
    std::size_t ropes() const { return world->ropeCount(); }
    void step() { world->step(); }
    // Folds every rope of this frame into acc; true when some rope passes through a tile.
    bool check(Accuracy& acc, bool* invariantBroken) const { return checkWorld(*world, acc, invariantBroken); }
    static bool checkWorld(const World& w, Accuracy& acc, bool* invariantBroken) {
        bool crossing = false;
        std::vector<umirope::Vec2<double>> pts;
        const umirope::TileMap& map = *w.map();
        for (const auto& r : w.ropes()) {
            pts.clear();
            auto conv = [](umirope::Vec2<T> v) { return umirope::Vec2<double>{S::toFloat(v.x), S::toFloat(v.y)}; };
            pts.push_back(conv(r.endA().position));
            for (std::size_t i = 0; i < r.bends().size(); ++i) pts.push_back(conv(r.bends()[i].point));
            pts.push_back(conv(r.endB().position));
            noteLength(acc, polylineLength(pts), S::toFloat(r.length()));
            if (polylineCrosses(map, pts)) crossing = true;
            if (!umirope::checkRopePolyline(map, pts).empty()) *invariantBroken = true;
        }
        return crossing;
    }
};

// ---------------------------------------------------------------------------------------------
// Box2D chain: the usual Box2D rope. 20 thin boxes (1 m × 0.2 m) joined end to end by revolute
// joints, the first pinned to the hook, plus a distance joint from the hook to the far end of the
// last link with maxLength = the rope's length (the 2.4 replacement of b2RopeJoint). The links
// collide with one static box per solid tile and with nothing else (not with each other, not with
// other ropes). Default world settings (sleeping and continuous collision on).
//
// Two layouts of the same ropes:
//  - OneWorldPerRope: each rope and its cell's tiles in a b2World of its own. Box2D's cost per rope
//    is then the same for any N; this is the twin the bar is measured against.
//  - SharedWorld: all ropes and tiles in one b2World, as a game would hold them. Box2D 2.4's
//    continuous collision (b2World::SolveTOI) goes through every contact of the world for each
//    time-of-impact event, so its cost per rope grows with N.
inline constexpr float kLinkHalfThickness = 0.1f; // m (0.8 px)
inline constexpr int kVelocityIterations = 8;
inline constexpr int kPositionIterations = 3;

enum class ChainWorlds { OneWorldPerRope, SharedWorld };

struct Box2DChainScene {
    std::vector<std::unique_ptr<b2World>> worlds;
    const umirope::TileMap* map = nullptr;
    struct Chain {
        b2Vec2 hook;
        std::vector<b2Body*> links;
        std::vector<b2RevoluteJoint*> joints; // joints[k] joins link k−1 to link k (k ≥ 1)
    };
    std::vector<Chain> chains;

    // withRopes = false builds the tiles alone (to measure the scenery's memory).
    Box2DChainScene(const SharedLayout& layout, ChainWorlds mode, bool withRopes = true) : map(&layout.map) {
        const std::size_t n = layout.hooks.size();
        chains.reserve(n);
        if (mode == ChainWorlds::SharedWorld) {
            b2World& w = newWorld();
            b2Body* ground = addTiles(w, layout.solids.data(), layout.solids.size());
            for (std::size_t i = 0; i < n && withRopes; ++i) addChain(w, ground, layout.hooks[i]);
        } else {
            const std::size_t per = layout.solids.size() / std::max<std::size_t>(1, n); // tiles per cell
            for (std::size_t i = 0; i < n; ++i) {
                b2World& w = newWorld();
                b2Body* ground = addTiles(w, layout.solids.data() + i * per, per);
                if (withRopes) addChain(w, ground, layout.hooks[i]);
            }
        }
    }
    std::size_t ropes() const { return chains.size(); }
    void step() {
        for (auto& w : worlds) w->Step(kDt, kVelocityIterations, kPositionIterations);
    }
    // The rope's polyline, px: the hook, each joint between links (midpoint of its two anchors),
    // the far end of the last link.
    void polyline(const Chain& c, std::vector<umirope::Vec2<double>>& pts) const {
        pts.clear();
        auto px = [](b2Vec2 v) { return umirope::Vec2<double>{double(v.x) * kPxPerMeter, double(v.y) * kPxPerMeter}; };
        pts.push_back(px(c.hook));
        for (std::size_t k = 1; k < c.joints.size(); ++k)
            pts.push_back(px(0.5f * (c.joints[k]->GetAnchorA() + c.joints[k]->GetAnchorB())));
        pts.push_back(px(c.links.back()->GetWorldPoint(b2Vec2(0.5f * linkLength(), 0.0f))));
    }
    bool check(Accuracy& acc, bool*) const {
        bool crossing = false;
        std::vector<umirope::Vec2<double>> pts;
        for (const auto& c : chains) {
            polyline(c, pts);
            noteLength(acc, polylineLength(pts), kRopeLength);
            if (polylineCrosses(*map, pts)) crossing = true;
        }
        return crossing;
    }

private:
    static constexpr float linkLength() { return kRopeLength / kRopeTiles / kPxPerMeter; } // m

    b2World& newWorld() {
        worlds.push_back(std::make_unique<b2World>(b2Vec2(0.0f, kGravityMeters)));
        return *worlds.back();
    }
    // One static body holding a box fixture per tile.
    static b2Body* addTiles(b2World& w, const TileXY* tiles, std::size_t count) {
        b2BodyDef groundDef;
        b2Body* ground = w.CreateBody(&groundDef);
        const float tileM = kTile / kPxPerMeter;
        for (std::size_t i = 0; i < count; ++i) {
            b2PolygonShape box;
            box.SetAsBox(0.5f * tileM, 0.5f * tileM, b2Vec2((tiles[i].x + 0.5f) * tileM, (tiles[i].y + 0.5f) * tileM),
                         0.0f);
            b2FixtureDef fd;
            fd.shape = &box;
            fd.filter.categoryBits = 0x0001;
            fd.filter.maskBits = 0x0002;
            ground->CreateFixture(&fd);
        }
        return ground;
    }
    void addChain(b2World& w, b2Body* ground, umirope::Vec2<float> h) {
        const float linkLen = linkLength();
        Chain c;
        c.hook = b2Vec2(h.x / kPxPerMeter, h.y / kPxPerMeter);
        b2PolygonShape shape;
        shape.SetAsBox(0.5f * linkLen, kLinkHalfThickness);
        b2FixtureDef fd;
        fd.shape = &shape;
        fd.density = 1.0f;
        fd.friction = 0.2f;
        fd.filter.categoryBits = 0x0002;
        fd.filter.maskBits = 0x0001;
        b2Body* prev = ground;
        for (int i = 0; i < kRopeTiles; ++i) {
            b2BodyDef bd;
            bd.type = b2_dynamicBody;
            bd.position = c.hook + b2Vec2((i + 0.5f) * linkLen, 0.0f);
            b2Body* link = w.CreateBody(&bd);
            link->CreateFixture(&fd);
            b2RevoluteJointDef jd;
            jd.Initialize(prev, link, c.hook + b2Vec2(i * linkLen, 0.0f));
            c.links.push_back(link);
            c.joints.push_back(static_cast<b2RevoluteJoint*>(w.CreateJoint(&jd)));
            prev = link;
        }
        b2DistanceJointDef dd;
        dd.bodyA = ground;
        dd.bodyB = prev;
        dd.localAnchorA = c.hook;
        dd.localAnchorB = b2Vec2(0.5f * linkLen, 0.0f);
        dd.length = kRopeTiles * linkLen;
        dd.minLength = 0.0f;
        dd.maxLength = kRopeTiles * linkLen;
        w.CreateJoint(&dd);
        chains.push_back(std::move(c));
    }
};

// ---------------------------------------------------------------------------------------------
// Box2D b2Rope: 21 vertices (the first pinned to the hook, mass 0; the others 1 kg), PBD
// stretching with stiffness 1, 8 iterations, no bending resistance (spring bending model at
// 0 Hz, which applies no force), no damping. b2Rope cannot collide with anything: it swings
// straight through the column, and the checker counts those frames. Its positions are private;
// they are read back through b2Rope::Draw with a b2Draw that records the segments.
inline constexpr int kB2RopeIterations = 8;

struct SegmentRecorder : b2Draw {
    std::vector<umirope::Vec2<double>>* out = nullptr;
    void DrawPolygon(const b2Vec2*, int32, const b2Color&) override {}
    void DrawSolidPolygon(const b2Vec2*, int32, const b2Color&) override {}
    void DrawCircle(const b2Vec2&, float, const b2Color&) override {}
    void DrawSolidCircle(const b2Vec2&, float, const b2Vec2&, const b2Color&) override {}
    void DrawSegment(const b2Vec2& p1, const b2Vec2& p2, const b2Color&) override {
        if (out->empty()) out->push_back({double(p1.x) * kPxPerMeter, double(p1.y) * kPxPerMeter});
        out->push_back({double(p2.x) * kPxPerMeter, double(p2.y) * kPxPerMeter});
    }
    void DrawTransform(const b2Transform&) override {}
    void DrawPoint(const b2Vec2&, float, const b2Color&) override {}
};

struct B2RopeScene {
    const umirope::TileMap* map = nullptr;
    std::vector<std::unique_ptr<b2Rope>> ropesList;
    std::vector<b2Vec2> hooks;

    // withRopes = false makes no rope (b2Rope has no scenery; kept for symmetry with the chain).
    explicit B2RopeScene(const SharedLayout& layout, bool withRopes = true) : map(&layout.map) {
        const int count = kRopeTiles + 1;
        const float linkLen = kRopeLength / kRopeTiles / kPxPerMeter;
        std::vector<b2Vec2> vertices(static_cast<std::size_t>(count));
        std::vector<float> masses(static_cast<std::size_t>(count), 1.0f);
        masses[0] = 0.0f;
        for (const auto& h : layout.hooks) {
            if (!withRopes) break;
            const b2Vec2 hook(h.x / kPxPerMeter, h.y / kPxPerMeter);
            for (int i = 0; i < count; ++i) vertices[static_cast<std::size_t>(i)] = b2Vec2(i * linkLen, 0.0f);
            b2RopeDef def;
            def.position = hook;
            def.vertices = vertices.data();
            def.count = count;
            def.masses = masses.data();
            def.gravity = b2Vec2(0.0f, kGravityMeters);
            def.tuning.stretchingModel = b2_pbdStretchingModel;
            def.tuning.stretchStiffness = 1.0f;
            def.tuning.bendingModel = b2_springAngleBendingModel;
            def.tuning.bendHertz = 0.0f;
            def.tuning.bendDamping = 0.0f;
            def.tuning.bendStiffness = 0.0f;
            def.tuning.damping = 0.0f;
            auto r = std::make_unique<b2Rope>();
            r->Create(def);
            ropesList.push_back(std::move(r));
            hooks.push_back(hook);
        }
    }
    std::size_t ropes() const { return ropesList.size(); }
    void step() {
        for (std::size_t i = 0; i < ropesList.size(); ++i) ropesList[i]->Step(kDt, kB2RopeIterations, hooks[i]);
    }
    bool check(Accuracy& acc, bool*) const {
        bool crossing = false;
        std::vector<umirope::Vec2<double>> pts;
        SegmentRecorder rec;
        rec.out = &pts;
        for (const auto& r : ropesList) {
            pts.clear();
            r->Draw(&rec);
            noteLength(acc, polylineLength(pts), kRopeLength);
            if (polylineCrosses(*map, pts)) crossing = true;
        }
        return crossing;
    }
};

} // namespace bench
