#pragma once
/// @file game.hpp
/// Umihara Kawase, playable: the player's box, the lure, the elastic wrapping line, moving
/// platforms and stalks, stepped one fixed 60 Hz frame at a time from an Input.
///
/// Sections: Player · Platform · Lure · GameStats · Game.
///
/// A frame, in order:
/// 1. The platforms move, carrying a rider and pushing the player out.
/// 2. The world steps. Each platform is one of its moving boxes (World::moveBox), so the line
///    wraps round a platform's corners as round a tile's, and a bend on one moves with it. A lure
///    hooked on a platform's face is carried with it (rope end A, a locked end on the box's face);
///    one hooked on a belt's top is carried along it (carryOnBelt, belt.hpp).
/// 3. A line the world cut (a platform trapped it against a wall: World::cutRopes) snaps.
/// 4. The controls and the rope's tension change the player's velocity.
/// 5. The player's box moves axis by axis through the tiles and platforms (exact tile traversal:
///    no tunnelling at any speed); a belt under the feet adds its speed along x, and near a 45°
///    slope the feet (the box's bottom centre) are kept on its surface.
/// 6. The rope's end B follows the box's centre along the same two legs, wrapping on the way.
/// 7. The lure flies, hooks (tile faces, slope diagonals, platforms) or comes back.
/// 8. The stalks react; the goal and falls are checked.
///
/// The rope is the library's Rope with both ends locked: the game drives them (driveEnd), steps
/// the world once a frame for the platforms and belts, and reads the geometry back. The
/// elasticity is the game's: a rest length (reeled at reelSpeed) and a spring on the stretch,
/// currentLength − rest, pulling the player toward the last bend.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"
#include "umirope/world.hpp"
#include "umirope_game/input.hpp"
#include "umirope_game/level.hpp"
#include "umirope_game/preset.hpp"
#include "umirope_game/stalk.hpp"

namespace umirope::game {

/// The player's body.
struct Player {
    Vec2<float> position{};  ///< px, top-left corner of the box
    Vec2<float> velocity{};  ///< px/frame
    bool grounded = false;   ///< standing on a tile or a platform after the last frame
    int groundPlatform = -1; ///< index of the platform stood on, or −1
    int facing = 1;          ///< +1 right, −1 left: the neutral cast goes up and this way
};

/// A moving platform now.
struct Platform {
    PlatformDef def;        ///< size and path
    Vec2<float> position{}; ///< px, top-left now
    Vec2<float> delta{};    ///< px, how far it moved in the last frame
    std::size_t target = 0; ///< index of the waypoint it heads for
    int direction = 1;      ///< +1 forward along the path, −1 back (ping-pong)
    Rect box() const { return {position.x, position.y, def.size.x, def.size.y}; } ///< px
};

/// What the lure is doing.
enum class LureState : std::uint8_t {
    Idle,      ///< in hand
    Flying,    ///< on its way out at castSpeed
    Returning, ///< coming back at returnSpeed after paying out maxLine
    Hooked,    ///< stuck in a tile surface or a platform: the rope is live
};

/// The lure now.
struct Lure {
    LureState state = LureState::Idle;
    Vec2<float> position{};  ///< px, the lure's tip (rope end A while flying or hooked)
    Vec2<float> direction{}; ///< unit vector of the cast
    int platform = -1;       ///< hooked platform index, or −1 for a tile
    Vec2<float> offset{};    ///< px, hook point minus the platform's top-left (platform hooks)
};

/// Counts of what happened, for the CLI and tests.
struct GameStats {
    std::uint64_t frames = 0;   ///< frames stepped
    std::uint64_t casts = 0;    ///< lure casts
    std::uint64_t hooks = 0;    ///< casts that hooked something
    std::uint64_t misses = 0;   ///< casts that came back
    std::uint64_t releases = 0; ///< lines let go with the release button
    std::uint64_t snaps = 0;    ///< lines snapped: by overstretching, or cut by a platform (cuts)
    std::uint64_t cuts = 0;     ///< of the snaps, lines a platform cut (trapped against a wall)
    std::uint64_t falls = 0;    ///< falls out of the map (respawned at the start)
};

/// A snap of the line: when, why and where, for the CLI's --json and the tests.
struct Snap {
    std::uint64_t frame = 0; ///< the frame it snapped on, counted from 1
    std::string reason;      ///< "overstretched", or the world's cut reason (describe(CutReason))
    Vec2<float> point{};     ///< px: the player's end (overstretched) or the trap's place
    int platform = -1;       ///< the platform whose box cut it, or −1
};

/// A running level.
class Game {
public:
    /// Starts level with the preset. Refuses a start where the player's box overlaps a solid
    /// tile, and non-positive sizes or speeds in the preset.
    static Result<Game> create(Level level, const Preset& preset = umiharaPreset());

    /// Advances one frame with the buttons held in `in`.
    void step(Input in);

    const Player& player() const { return player_; }
    /// Every snap so far, in order (GameStats::snaps of them).
    const std::vector<Snap>& snaps() const { return snaps_; }
    /// The player's box now, px.
    Rect playerBox() const {
        return {player_.position.x, player_.position.y, preset_.playerSize.x, preset_.playerSize.y};
    }
    /// Where the line is tied to the player (the box's centre), px.
    Vec2<float> playerAnchor() const {
        return {player_.position.x + preset_.playerSize.x * 0.5f, player_.position.y + preset_.playerSize.y * 0.5f};
    }
    const Lure& lure() const { return lure_; }
    /// The live rope (lure flying or hooked), null otherwise. End A is the lure, end B the player.
    const Rope* rope() const;
    /// The rope's rest length, px (its length()); 0 without a hooked rope.
    float restLength() const;
    /// How far the hooked rope is stretched past its rest length, px (0 when slack or unhooked).
    float stretch() const;
    /// The line as drawn: lure, bends, player (also while the lure returns); empty when idle.
    void linePoints(std::vector<Vec2<float>>& out) const;

    const std::vector<Platform>& platforms() const { return platforms_; }
    /// The world the line lives in: the level's map, the platforms as moving boxes (boxes(), in
    /// the platforms' order) and the line's rope.
    const World& world() const { return world_; }
    const std::vector<Stalk>& stalks() const { return stalks_; }
    const Level& level() const { return level_; }
    const TileMap& map() const { return level_.map; }
    const Preset& preset() const { return preset_; }
    const GameStats& stats() const { return stats_; }
    /// Frames stepped so far.
    std::uint64_t frame() const { return stats_.frames; }
    /// True once the player's box has touched the goal door.
    bool goalReached() const { return goalFrame_ >= 0; }
    /// The frame (counted from 1) on which the goal was first touched, or −1.
    long long goalFrame() const { return goalFrame_; }

private:
    Game(Level level, const Preset& preset);
    void movePlatforms();
    void applyControls(Input in, bool jumpPressed);
    void applyRopeTension();
    void movePlayer();
    void updateLure(Input in, bool castPressed);
    void startCast();
    void startReturn();
    void dropLine();
    /// Destroys the line's rope, if any.
    void releaseLine();
    void respawn();
    /// Moves the box by d along one axis through tiles and platforms; returns true if blocked.
    /// With slopes (a slope tile near the box), floor slopes (◢ ◣) never block the box (the feet
    /// meet them: settleFeet), ceiling slopes block as full tiles, and a move along x ignores
    /// the box's lowest half-width + |d| px, under a tile (the part a 45° floor may overlap).
    bool sweep(Vec2<float>& pos, float d, bool xAxis, int* hitPlatform, bool slopes = false) const;
    /// True when a slope tile lies within a tile of the box moved by its velocity.
    bool slopeNear() const;
    /// The belt speed under the feet of a player standing on tiles, px/frame (0 off belts).
    float beltUnderFeet() const;
    /// Puts the feet (the box's bottom centre) on the surface of the floor slope or tile they
    /// are inside, at most reach px below it; returns true if it lifted the box.
    bool settleFeet(float reach);
    /// Moves a grounded player down onto the floor under the feet (a slope's surface or a
    /// tile's top) at most reach px below them, so walking down a slope does not leave the
    /// ground; held: the box stands on a tile beside the feet (then only a slope counts).
    /// Returns true if the feet are on that floor.
    bool followFloorDown(float reach, bool held);
    /// Steps the world: the platforms' boxes go where movePlatforms put them (wrapping the line,
    /// carrying a lure hooked on one), a lure hooked on a belt's top is carried along it; a line
    /// the world cut snaps.
    void stepWorld();

    Level level_;
    Preset preset_;
    Player player_{};
    Lure lure_{};
    World world_; ///< the level's map, the platforms' boxes and the line's rope
    std::optional<RopeId> rope_;
    std::vector<BoxId> boxes_;           ///< the world's box for each platform, in the platforms' order
    std::vector<Vec2<float>> returning_; ///< the line's polyline while the lure comes back, px
    std::vector<Platform> platforms_;
    std::vector<Stalk> stalks_;
    std::vector<Vec2<float>> scratch_;
    Input previous_{};
    GameStats stats_{};
    std::vector<Snap> snaps_;
    long long goalFrame_ = -1;
    bool hasSlopes_ = false; ///< the map has slope tiles (else the box moves as it always has)
};

} // namespace umirope::game
