#pragma once
/// @file tilemap.hpp
/// The scenery: a grid of square tiles, each empty, full, or a 45° slope (half the square, cut on
/// its diagonal), and conveyor belts (full tiles whose top face moves).
///
/// Tile (cx, cy) covers [cx·T, (cx+1)·T) × [cy·T, (cy+1)·T) px, T = tileSize(). Outside the map
/// everything is empty. Grid vertex (vx, vy) sits at (vx·T, vy·T) px. The solid region is the
/// union of the tiles' closed polygons (squares and right triangles); only its interior is solid,
/// so a rope or an end may lie exactly on a face, straight or diagonal. Every vertex of that
/// region is a grid vertex, and a rope bends only at a convex one (isConvexCorner).

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "umirope/result.hpp"

namespace umirope {

/// What of a tile is solid. A slope is named for its solid half's right-angle corner: SlopeBR is
/// the lower-right half (◢, a floor rising to the right, ASCII '/'), SlopeBL the lower-left (◣,
/// '\\'), SlopeTR the upper-right (◥, '7'), SlopeTL the upper-left (◤, 'r').
enum class TileShape : std::uint8_t { Empty = 0, Full = 1, SlopeBR = 2, SlopeBL = 3, SlopeTR = 4, SlopeTL = 5 };

/// Number of TileShape values; a stored shape byte is below it.
inline constexpr int kTileShapeCount = 6;

/// Which of the eight 45° sectors around a tile's corner the tile's solid fills. Sector k is the
/// open cone between directions k·45° and (k+1)·45° from +x toward +y (y down, so clockwise on
/// screen): direction 0 is (1, 0), 1 is (1, 1), 2 is (0, 1), 3 is (−1, 1), and so on. corner is
/// 0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right of the tile; bit k of the result is
/// sector k as seen from that corner (a vertex).
std::uint8_t shapeSectors(TileShape shape, int corner);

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

    /// Default speed of an ASCII belt tile ('<' or '>'), px/frame: the player's walking speed
    /// in the shipped preset is 1.5 px/frame, so a belt at 1 carries but can be walked against.
    static constexpr float kDefaultBeltSpeed = 1.0f;
    /// Largest accepted |belt speed|, px/frame (a tile per frame at the largest tile size).
    static constexpr float kMaxBeltSpeed = 4096.0f;

    /// Parses the ASCII format, one character a tile: '#' full, '.' or ' ' empty, slopes '/' (◢),
    /// '\\' (◣), '7' (◥), 'r' (◤), belts '>' (top face moving right) and '<' (left). Lines
    /// starting with ';' are comments; a line "@belt SPEED" sets the speed, px/frame (finite,
    /// positive, at most kMaxBeltSpeed), of the belt tiles in the rows after it (default
    /// kDefaultBeltSpeed). Every row has the same number of tiles: a short row is refused with
    /// its line (a character missing from a wall would otherwise make a hole in it).
    /// sourceName names the input in error messages ("cave.txt:4: ...").
    static Result<TileMap> fromAscii(std::string_view text, int tileSize = 8, std::string_view sourceName = "<map>");

    /// True when c is one of fromAscii's tile characters ('#', '.', ' ', '/', '\\', '7', 'r',
    /// '<', '>'): formats that embed the map among other characters (a game's levels) ask this.
    static bool isAsciiTile(char c);

    /// Reads and parses an ASCII map file.
    static Result<TileMap> loadAscii(const std::string& path, int tileSize = 8);

    /// The map as ASCII, one row a line, with "@belt" lines where belt speeds change; fromAscii
    /// reads it back (belt speeds as printed with 9 significant digits, so exactly).
    std::string toAscii() const;

    int width() const { return width_; }       ///< tiles
    int height() const { return height_; }     ///< tiles
    int tileSize() const { return tileSize_; } ///< px per tile side

    /// The shape of tile (cx, cy); Empty outside the map.
    TileShape shape(int cx, int cy) const {
        if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return TileShape::Empty;
        return static_cast<TileShape>(tiles_[index(cx, cy)]);
    }

    /// True when tile (cx, cy) has any solid part (full or a slope); false outside the map.
    bool solid(int cx, int cy) const { return shape(cx, cy) != TileShape::Empty; }

    /// True when tile (cx, cy) is a full square.
    bool full(int cx, int cy) const { return shape(cx, cy) == TileShape::Full; }

    /// Sets tile (cx, cy) full or empty; ignored outside the map. Takes a new stamp() when the
    /// tile changes. Clears a belt on the tile.
    void setSolid(int cx, int cy, bool isSolid) { setShape(cx, cy, isSolid ? TileShape::Full : TileShape::Empty); }

    /// Sets the shape of tile (cx, cy); ignored outside the map or for a shape byte out of range.
    /// Takes a new stamp() when the tile changes. Clears a belt on the tile.
    void setShape(int cx, int cy, TileShape shape);

    /// The speed of the belt on tile (cx, cy), px/frame (+ right, − left): how far its top face
    /// moves a frame. 0 where there is no belt.
    float beltSpeed(int cx, int cy) const;

    /// Makes tile (cx, cy) a belt (a full tile) moving at speed px/frame, or, for speed 0, no belt
    /// (the tile stays full). Refuses a speed that is not finite or over kMaxBeltSpeed, and a
    /// tile outside the map. Takes a new stamp() when anything changes.
    Status setBelt(int cx, int cy, float speed);

    /// Number of belt tiles.
    std::size_t beltCount() const { return belts_.size(); }

    /// Names the map's contents: a number no other map or edit in this process has had, taken
    /// anew by every setSolid that changes a tile (a copy keeps it while it is unchanged). A
    /// rope's quiet-move certificates (detail/certificate.hpp) hold only for the stamp they saw.
    std::uint64_t stamp() const { return stamp_; }

    /// Which of the four tiles around vertex (vx, vy) have a solid part: bit 0 up-left
    /// (vx−1, vy−1), bit 1 up-right (vx, vy−1), bit 2 down-left (vx−1, vy), bit 3 down-right
    /// (vx, vy). Exact geometry at the vertex is sectorMask's.
    std::uint8_t cornerMask(int vx, int vy) const {
        return static_cast<std::uint8_t>((solid(vx - 1, vy - 1) ? 1 : 0) | (solid(vx, vy - 1) ? 2 : 0) |
                                         (solid(vx - 1, vy) ? 4 : 0) | (solid(vx, vy) ? 8 : 0));
    }

    /// Which of the eight 45° sectors around vertex (vx, vy) are solid (see shapeSectors): bit k
    /// is the open cone between directions k·45° and (k+1)·45°. Full tiles fill two sectors at
    /// each corner, a slope one or two at the corners of its triangle.
    std::uint8_t sectorMask(int vx, int vy) const {
        return static_cast<std::uint8_t>(shapeSectors(shape(vx - 1, vy - 1), 3) | shapeSectors(shape(vx, vy - 1), 2) |
                                         shapeSectors(shape(vx - 1, vy), 1) | shapeSectors(shape(vx, vy), 0));
    }

    /// True when a sector mask has a convex corner: some run of solid sectors, cyclically, spans
    /// under 180° (at most three sectors) and some sector is free. One full tile (two sectors),
    /// two diagonal ones, a slope's tip (one) and the top of a ramp meeting a flat top (three)
    /// are convex; a flat face or a straight ramp (four) is not.
    static bool convexSectors(std::uint8_t sectors);

    /// True at a convex corner of the solid region (convexSectors of sectorMask). False outside
    /// the vertex grid [0, width] × [0, height].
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
    /// True when vertex row vy has a convex corner with vx in [vx0, vx1] (a word per 64 vertices).
    bool anyConvexCornerInRow(int vy, int vx0, int vx1) const {
        return anyBits(rowBits_.data() + static_cast<std::size_t>(vy) * rowWords_, vx0, vx1);
    }

    /// True when every tile of columns [cx0, cx1) and rows [cy0, cy1) is empty; tiles outside the
    /// map count as empty. Reads a word per 64 tiles along the rectangle's longer side and one per
    /// line across it, so a rope's certificate boxes (detail/certificate.hpp) cost little to grow.
    bool emptyRect(std::int64_t cx0, std::int64_t cy0, std::int64_t cx1, std::int64_t cy1) const {
        cx0 = std::max<std::int64_t>(cx0, 0);
        cy0 = std::max<std::int64_t>(cy0, 0);
        cx1 = std::min<std::int64_t>(cx1, width_);
        cy1 = std::min<std::int64_t>(cy1, height_);
        if (cx1 <= cx0 || cy1 <= cy0) return true;
        const bool byRows = cx1 - cx0 >= cy1 - cy0;
        const std::uint64_t* bits = byRows ? solidRows_.data() : solidColumns_.data();
        const std::size_t words = byRows ? solidRowWords_ : solidColWords_;
        const int lo = static_cast<int>(byRows ? cx0 : cy0), hi = static_cast<int>(byRows ? cx1 : cy1) - 1;
        for (std::int64_t line = byRows ? cy0 : cx0; line < (byRows ? cy1 : cx1); ++line)
            if (anyBits(bits + static_cast<std::size_t>(line) * words, lo, hi)) return false;
        return true;
    }

    /// emptyRect for a strip one tile wide: tile column cx, rows [cy0, cy1). Reads a word per 64
    /// tiles along it, with none of the rectangle's choices (a box grows a strip at a time).
    bool emptyColumn(std::int64_t cx, std::int64_t cy0, std::int64_t cy1) const {
        return emptyLine(solidColumns_.data(), solidColWords_, width_, height_, cx, cy0, cy1);
    }
    /// emptyRect for tile row cy, columns [cx0, cx1).
    bool emptyRow(std::int64_t cy, std::int64_t cx0, std::int64_t cx1) const {
        return emptyLine(solidRows_.data(), solidRowWords_, height_, width_, cy, cx0, cx1);
    }

    /// Number of tiles with a solid part.
    std::int64_t solidCount() const;

    /// Number of slope tiles.
    std::int64_t slopeCount() const;

private:
    TileMap(int width, int height, int tileSize);
    std::size_t index(int cx, int cy) const {
        return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(cx);
    }
    void updateCorner(int vx, int vy);
    // Word w of the bit string at words, keeping only the bits in [lo, hi].
    static std::uint64_t wordIn(const std::uint64_t* words, int w, int lo, int hi) {
        std::uint64_t bits = words[w];
        if (w == (lo >> 6)) bits &= ~std::uint64_t{0} << (lo & 63);
        if (w == (hi >> 6) && (hi & 63) != 63) bits &= (std::uint64_t{1} << ((hi & 63) + 1)) - 1;
        return bits;
    }
    template <class F>
    static void scanBits(const std::uint64_t* words, int lo, int hi, F&& f) {
        if (hi < lo) return;
        for (int w = lo >> 6; w <= (hi >> 6); ++w) {
            for (std::uint64_t bits = wordIn(words, w, lo, hi); bits; bits &= bits - 1)
                f(w * 64 + __builtin_ctzll(bits));
        }
    }
    // True when any bit in [lo, hi] of the bit string at words is set.
    static bool anyBits(const std::uint64_t* words, int lo, int hi) {
        for (int w = lo >> 6; w <= (hi >> 6); ++w)
            if (wordIn(words, w, lo, hi)) return true;
        return false;
    }

    // True when line `line` (of `lines`) of the bit strings at bits, `words` words a line, has no
    // bit set in [lo, hi) (clipped to [0, length)); a line outside counts as empty.
    static bool emptyLine(const std::uint64_t* bits, std::size_t words, int lines, int length, std::int64_t line,
                          std::int64_t lo, std::int64_t hi) {
        if (line < 0 || line >= lines) return true;
        lo = std::max<std::int64_t>(lo, 0);
        hi = std::min<std::int64_t>(hi, length);
        return hi <= lo ||
               !anyBits(bits + static_cast<std::size_t>(line) * words, static_cast<int>(lo), static_cast<int>(hi) - 1);
    }

    /// A fresh stamp: a process-wide counter, so two maps never share one by chance.
    static std::uint64_t nextStamp();

    int width_ = 0;
    int height_ = 0;
    std::uint64_t stamp_ = 0;
    int tileSize_ = 8;
    std::vector<std::uint8_t> tiles_;    // a TileShape a tile
    std::map<std::size_t, float> belts_; // tile index -> speed, px/frame (few tiles are belts)
    // Convex corners of the vertex grid as bits, by column and by row, kept by setSolid, so the
    // wrap sweep finds candidate corners without testing every vertex it covers.
    std::size_t colWords_ = 0; // 64-bit words per vertex column
    std::size_t rowWords_ = 0; // per vertex row
    std::vector<std::uint64_t> columnBits_;
    std::vector<std::uint64_t> rowBits_;
    // Tiles with a solid part as bits, by tile row and by tile column, kept by setShape.
    std::size_t solidRowWords_ = 0; // words per tile row
    std::size_t solidColWords_ = 0; // per tile column
    std::vector<std::uint64_t> solidRows_;
    std::vector<std::uint64_t> solidColumns_;
};

} // namespace umirope
