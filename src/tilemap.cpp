#include "umirope/tilemap.hpp"

#include <atomic>

#include "umirope/lines.hpp"
#include "umirope/read_file.hpp"

namespace umirope {

TileMap::TileMap(int width, int height, int tileSize)
    : width_(width), height_(height), stamp_(nextStamp()), tileSize_(tileSize),
      tiles_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0),
      colWords_((static_cast<std::size_t>(height) + 1 + 63) / 64),
      rowWords_((static_cast<std::size_t>(width) + 1 + 63) / 64),
      columnBits_((static_cast<std::size_t>(width) + 1) * colWords_, 0),
      rowBits_((static_cast<std::size_t>(height) + 1) * rowWords_, 0) {}

std::uint64_t TileMap::nextStamp() {
    static std::atomic<std::uint64_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

void TileMap::updateCorner(int vx, int vy) {
    if (vx < 0 || vy < 0 || vx > width_ || vy > height_) return;
    const std::uint8_t m = cornerMask(vx, vy);
    const bool convex = m == 1 || m == 2 || m == 4 || m == 8 || m == 9 || m == 6;
    std::uint64_t& c = columnBits_[static_cast<std::size_t>(vx) * colWords_ + static_cast<std::size_t>(vy >> 6)];
    std::uint64_t& r = rowBits_[static_cast<std::size_t>(vy) * rowWords_ + static_cast<std::size_t>(vx >> 6)];
    const std::uint64_t cb = std::uint64_t{1} << (vy & 63), rb = std::uint64_t{1} << (vx & 63);
    c = convex ? (c | cb) : (c & ~cb);
    r = convex ? (r | rb) : (r & ~rb);
}

Result<TileMap> TileMap::create(int width, int height, int tileSize) {
    if (tileSize <= 0 || tileSize > kMaxTileSize)
        return Error{"tile size " + std::to_string(tileSize) + " px is out of range (1 to " +
                     std::to_string(kMaxTileSize) + ")"};
    if (width <= 0 || height <= 0)
        return Error{"map size " + std::to_string(width) + "x" + std::to_string(height) +
                     " tiles is empty; both sides must be at least 1"};
    if (width > kMaxSide || height > kMaxSide || std::int64_t{width} * std::int64_t{height} > kMaxTiles)
        return Error{"map size " + std::to_string(width) + "x" + std::to_string(height) +
                     " tiles is too large (at most " + std::to_string(kMaxSide) + " a side and " +
                     std::to_string(kMaxTiles) + " tiles)"};
    if (std::int64_t{width} * tileSize > (std::int64_t{1} << 24) ||
        std::int64_t{height} * tileSize > (std::int64_t{1} << 24))
        return Error{"map extent is over 16777216 px a side; use fewer or smaller tiles"};
    return TileMap(width, height, tileSize);
}

Result<TileMap> TileMap::fromAscii(std::string_view text, int tileSize, std::string_view sourceName) {
    std::vector<std::string_view> rows;
    std::vector<int> rowLine;
    LineReader lines(text);
    while (const auto next = lines.next()) {
        const std::string_view line = next->text;
        const int lineNo = next->number;
        const bool last = next->last;
        if (!(line.empty() && last) && !(line.size() > 0 && line.front() == ';')) {
            for (std::size_t i = 0; i < line.size(); ++i) {
                const char c = line[i];
                if (c != '#' && c != '.' && c != ' ') {
                    std::string shown = (c >= 32 && c < 127) ? std::string(1, c)
                                                             : "byte " + std::to_string(static_cast<unsigned char>(c));
                    return Error{std::string(sourceName) + ":" + std::to_string(lineNo) + ":" + std::to_string(i + 1) +
                                 ": expected '#', '.' or ' ', got '" + shown + "'"};
                }
            }
            rows.push_back(line);
            rowLine.push_back(lineNo);
        }
    }
    // Trailing empty rows carry no tiles; keep interior empty rows (they are empty tile rows).
    while (!rows.empty() && rows.back().empty()) rows.pop_back();
    if (rows.empty()) return Error{std::string(sourceName) + ": no map rows (only comments or nothing)"};
    std::size_t width = 0;
    for (auto r : rows) width = r.size() > width ? r.size() : width;
    if (width == 0) return Error{std::string(sourceName) + ": every map row is empty"};
    if (width > static_cast<std::size_t>(kMaxSide) || rows.size() > static_cast<std::size_t>(kMaxSide))
        return Error{std::string(sourceName) + ": map of " + std::to_string(width) + "x" + std::to_string(rows.size()) +
                     " tiles is too large"};
    auto made = create(static_cast<int>(width), static_cast<int>(rows.size()), tileSize);
    if (!made) return Error{std::string(sourceName) + ": " + made.error().message};
    TileMap map = std::move(made).value();
    for (std::size_t y = 0; y < rows.size(); ++y)
        for (std::size_t x = 0; x < rows[y].size(); ++x)
            if (rows[y][x] == '#') map.setSolid(static_cast<int>(x), static_cast<int>(y), true);
    return map;
}

Result<TileMap> TileMap::loadAscii(const std::string& path, int tileSize) {
    auto text = readWholeFile(path, "map");
    if (!text) return text.error();
    return fromAscii(text.value(), tileSize, path);
}

std::string TileMap::toAscii() const {
    std::string out;
    out.reserve(static_cast<std::size_t>(width_ + 1) * static_cast<std::size_t>(height_));
    for (int y = 0; y < height_; ++y) {
        for (int x = 0; x < width_; ++x) out.push_back(solid(x, y) ? '#' : '.');
        out.push_back('\n');
    }
    return out;
}

void TileMap::setSolid(int cx, int cy, bool isSolid) {
    if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return;
    std::uint8_t& t =
        tiles_[static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(cx)];
    if ((t != 0) == isSolid) return;
    t = isSolid ? 1 : 0;
    stamp_ = nextStamp();
    for (int dy = 0; dy <= 1; ++dy)
        for (int dx = 0; dx <= 1; ++dx) updateCorner(cx + dx, cy + dy);
}

std::int64_t TileMap::solidCount() const {
    std::int64_t n = 0;
    for (auto t : tiles_) n += t;
    return n;
}

} // namespace umirope
