#pragma once
/// @file tilemap.hpp
/// The scenery: a grid of solid and empty square tiles.
///
/// Tile (cx, cy) covers [cx·T, (cx+1)·T) × [cy·T, (cy+1)·T) px, T = tileSize(). Outside the map
/// everything is empty. Grid vertex (vx, vy) sits at (vx·T, vy·T) px. A rope can bend only at a
/// convex corner of the solid region: a vertex with exactly one solid tile among the four around
/// it, or two diagonal ones. Collision treats a tile's interior (the open square) as solid, so a
/// rope or an end may lie exactly on a tile's edge.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "umirope/result.hpp"

namespace umirope {

class TileMap {
public:
    /// Largest accepted width or height, tiles.
    static constexpr int kMaxSide = 65536;
    /// Largest accepted width × height, tiles (4096² maps fit; 16 MiB of tiles).
    static constexpr std::int64_t kMaxTiles = std::int64_t{1} << 26;
    /// Largest accepted tile size, px.
    static constexpr int kMaxTileSize = 4096;

    /// An empty map of width × height tiles of tileSize px. Refuses non-positive or absurd sizes.
    static Result<TileMap> create(int width, int height, int tileSize = 8);

    /// Parses the ASCII format: '#' solid, '.' or ' ' empty, lines starting with ';' are
    /// comments; rows may differ in length (short rows are padded with empty tiles). sourceName
    /// names the input in error messages ("cave.txt:4: ...").
    static Result<TileMap> fromAscii(std::string_view text, int tileSize = 8, std::string_view sourceName = "<map>");

    /// Reads and parses an ASCII map file.
    static Result<TileMap> loadAscii(const std::string& path, int tileSize = 8);

    /// The map as ASCII ('#' and '.'), one row a line; fromAscii reads it back.
    std::string toAscii() const;

    int width() const { return width_; }       ///< tiles
    int height() const { return height_; }     ///< tiles
    int tileSize() const { return tileSize_; } ///< px per tile side

    /// True when tile (cx, cy) is solid; false outside the map.
    bool solid(int cx, int cy) const {
        if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return false;
        return tiles_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(cx)] !=
               0;
    }

    /// Sets tile (cx, cy); ignored outside the map. Takes a new stamp() when the tile changes.
    void setSolid(int cx, int cy, bool isSolid);

    /// Names the map's contents: a number no other map or edit in this process has had, taken
    /// anew by every setSolid that changes a tile (a copy keeps it while it is unchanged). A
    /// rope's quiet-move certificates (detail/certificate.hpp) hold only for the stamp they saw.
    std::uint64_t stamp() const { return stamp_; }

    /// Which of the four tiles around vertex (vx, vy) are solid: bit 0 up-left (vx−1, vy−1),
    /// bit 1 up-right (vx, vy−1), bit 2 down-left (vx−1, vy), bit 3 down-right (vx, vy).
    std::uint8_t cornerMask(int vx, int vy) const {
        return static_cast<std::uint8_t>((solid(vx - 1, vy - 1) ? 1 : 0) | (solid(vx, vy - 1) ? 2 : 0) |
                                         (solid(vx - 1, vy) ? 4 : 0) | (solid(vx, vy) ? 8 : 0));
    }

    /// True at a convex corner of the solid region: exactly one solid tile around the vertex,
    /// or two diagonal ones. False outside the vertex grid [0, width] × [0, height].
    bool isConvexCorner(int vx, int vy) const {
        if (vx < 0 || vy < 0 || vx > width_ || vy > height_) return false;
        return (columnBits_[static_cast<std::size_t>(vx) * colWords_ + static_cast<std::size_t>(vy >> 6)] >>
                (vy & 63)) &
               1u;
    }

    /// Calls f(vx, vy) for every convex corner on vertex column vx with vy in [vy0, vy1], in
    /// increasing vy. Costs a word per 64 vertices, so scanning open space is nearly free.
    template <class F>
    void forEachConvexCornerInColumn(int vx, int vy0, int vy1, F&& f) const {
        scanBits(columnBits_.data() + static_cast<std::size_t>(vx) * colWords_, vy0, vy1, [&](int vy) { f(vx, vy); });
    }
    /// Calls f(vx, vy) for every convex corner on vertex row vy with vx in [vx0, vx1].
    template <class F>
    void forEachConvexCornerInRow(int vy, int vx0, int vx1, F&& f) const {
        scanBits(rowBits_.data() + static_cast<std::size_t>(vy) * rowWords_, vx0, vx1, [&](int vx) { f(vx, vy); });
    }

    /// Number of solid tiles.
    std::int64_t solidCount() const;

private:
    TileMap(int width, int height, int tileSize);
    void updateCorner(int vx, int vy);
    template <class F>
    static void scanBits(const std::uint64_t* words, int lo, int hi, F&& f) {
        if (hi < lo) return;
        for (int w = lo >> 6; w <= (hi >> 6); ++w) {
            std::uint64_t bits = words[w];
            if (w == (lo >> 6)) bits &= ~std::uint64_t{0} << (lo & 63);
            if (w == (hi >> 6) && (hi & 63) != 63) bits &= (std::uint64_t{1} << ((hi & 63) + 1)) - 1;
            while (bits) {
                const int b = __builtin_ctzll(bits);
                f(w * 64 + b);
                bits &= bits - 1;
            }
        }
    }

    /// A fresh stamp: a process-wide counter, so two maps never share one by chance.
    static std::uint64_t nextStamp();

    int width_ = 0;
    int height_ = 0;
    std::uint64_t stamp_ = 0;
    int tileSize_ = 8;
    std::vector<std::uint8_t> tiles_;
    // Convex corners of the vertex grid as bits, by column and by row, kept by setSolid, so the
    // wrap sweep finds candidate corners without testing every vertex it covers.
    std::size_t colWords_ = 0; // 64-bit words per vertex column
    std::size_t rowWords_ = 0; // per vertex row
    std::vector<std::uint64_t> columnBits_;
    std::vector<std::uint64_t> rowBits_;
};

} // namespace umirope
