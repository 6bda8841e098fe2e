#pragma once
// The quiet-move state a rope holds (its two end certificates and two spares): the class, with
// its calls declared. quiet_moves.hpp defines them; only the rope's implementation includes it.

#include "umirope/detail/certificate_state.hpp"
#include "umirope/vec2.hpp"

namespace umirope {
class TileMap;
namespace detail {
template <class T>
struct BoxSet;
struct Blocks;

/// A rope's two end certificates, and the cones each end left last (for a swing back). Plain
/// data: copying a rope copies them. The rope's chain as the moving end sees it comes in as a
/// Key: index() (0 A, 1 B), chain() (the chain generation), bends(), pivot() (the neighbour of
/// the end), beforePivot() (Q: the bend before the pivot, else the other end), other() (the
/// other end's Particle).
template <class T>
class QuietMoves {
public:
    /// True when end key.index()'s certificate proves the move s→t quiet beside the tiles and the
    /// boxes of the set (building it when it can): the exact path would only move the end. A move
    /// into the face the end lies on is answered too: t becomes the point the exact code stops it
    /// on, and the face it stopped on goes to blocks (left untouched otherwise).
    template <class Key>
    UMIROPE_INLINE bool tryMove(const Key& key, Vec2<T> s, Vec2<T>& t, const TileMap& map, const BoxSet<T>& boxes,
                                Blocks& blocks);

private:
    template <class Key>
    UMIROPE_NOINLINE bool tryHarder(const Key& key, Vec2<T> s, Vec2<T>& t, const TileMap& map, const BoxSet<T>& boxes,
                                    Blocks& blocks);
    template <class Key>
    bool makeCone(const Key& key, EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> t);
    template <class Key>
    bool buildConeAfterFree(const Key& key, EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> t);
    template <class Key>
    bool buildPairAfterFree(const Key& key, EndCertificate<T>& c, const TileMap& map, Vec2<T> s, Vec2<T> t);
    template <class Key>
    bool keyCone(const Key& key, EndCertificate<T>& c, Vec2<T> w);

    EndCertificate<T> certs_[2]{};  // A, B
    EndCertificate<T> spares_[2]{}; // the cone each end left last, for a swing back
};

} // namespace detail
} // namespace umirope
