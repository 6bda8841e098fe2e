#include "umirope/tilemap.hpp"

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "umirope/detail/lines.hpp"
#include "umirope/detail/read_file.hpp"
#include "umirope/limits.hpp"

namespace umirope {

TileMap::TileMap(int width, int height, int tileSize)
    : width_(width), height_(height), stamp_(nextStamp()), tileSize_(tileSize),
      tiles_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0),
      colWords_((static_cast<std::size_t>(height) + 1 + 63) / 64),
      rowWords_((static_cast<std::size_t>(width) + 1 + 63) / 64),
      columnBits_((static_cast<std::size_t>(width) + 1) * colWords_, 0),
      rowBits_((static_cast<std::size_t>(height) + 1) * rowWords_, 0),
      solidRowWords_((static_cast<std::size_t>(width) + 63) / 64),
      solidColWords_((static_cast<std::size_t>(height) + 63) / 64),
      solidRows_(static_cast<std::size_t>(height) * solidRowWords_, 0),
      solidColumns_(static_cast<std::size_t>(width) * solidColWords_, 0) {}

std::uint64_t TileMap::nextStamp() {
    static std::atomic<std::uint64_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

std::uint8_t shapeSectors(TileShape shape, int corner) {
    // [shape][corner: top-left, top-right, bottom-left, bottom-right]. Seen from its top-left
    // corner a tile lies in sectors 0–1, from its top-right in 2–3, bottom-right 4–5,
    // bottom-left 6–7; a slope keeps the sectors its triangle covers there.
    static constexpr std::uint8_t kTable[kTileShapeCount][4] = {
        {0x00, 0x00, 0x00, 0x00}, // empty
        {0x03, 0x0C, 0xC0, 0x30}, // full
        {0x00, 0x04, 0x80, 0x30}, // ◢: tips at top-right and bottom-left, right angle bottom-right
        {0x02, 0x00, 0xC0, 0x10}, // ◣
        {0x01, 0x0C, 0x00, 0x20}, // ◥
        {0x03, 0x08, 0x40, 0x00}, // ◤
    };
    const int s = static_cast<int>(shape);
    if (s < 0 || s >= kTileShapeCount || corner < 0 || corner > 3) return 0;
    return kTable[s][corner];
}

bool TileMap::convexSectors(std::uint8_t sectors) {
    if (sectors == 0 || sectors == 0xFF) return false;
    for (int k = 0; k < 8; ++k) {
        const bool starts = ((sectors >> k) & 1u) && !((sectors >> ((k + 7) & 7)) & 1u);
        if (!starts) continue;
        int run = 0;
        while (run < 8 && ((sectors >> ((k + run) & 7)) & 1u)) ++run;
        if (run <= 3) return true;
    }
    return false;
}

void TileMap::updateCorner(int vx, int vy) {
    if (vx < 0 || vy < 0 || vx > width_ || vy > height_) return;
    const bool convex = convexSectors(sectorMask(vx, vy));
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
        return Error{"map extent is over " + coordinateLimitText() + " px a side; use fewer or smaller tiles"};
    return TileMap(width, height, tileSize);
}

namespace {

// A tile character of the ASCII format: its shape and belt direction (+1 '>', −1 '<', else 0).
bool asciiTile(char c, TileShape& shape, int& belt) {
    belt = 0;
    switch (c) {
    case '.':
    case ' ':
        shape = TileShape::Empty;
        return true;
    case '#':
        shape = TileShape::Full;
        return true;
    case '/':
        shape = TileShape::SlopeBR;
        return true;
    case '\\':
        shape = TileShape::SlopeBL;
        return true;
    case '7':
        shape = TileShape::SlopeTR;
        return true;
    case 'r':
        shape = TileShape::SlopeTL;
        return true;
    case '>':
        shape = TileShape::Full;
        belt = 1;
        return true;
    case '<':
        shape = TileShape::Full;
        belt = -1;
        return true;
    default:
        return false;
    }
}

char asciiChar(TileShape shape, float belt) {
    if (belt > 0.0f) return '>';
    if (belt < 0.0f) return '<';
    static constexpr char kChars[kTileShapeCount] = {'.', '#', '/', '\\', '7', 'r'};
    return kChars[static_cast<int>(shape)];
}

// "@belt SPEED": the speed of the belt tiles in the rows that follow, px/frame.
Result<float> beltDirective(std::string_view line, std::string_view where) {
    std::string_view rest = line.substr(5);
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.remove_suffix(1);
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
    if (rest.empty() || ec != std::errc{} || end != rest.data() + rest.size())
        return Error{std::string(where) + ": expected \"@belt SPEED\" with SPEED a number of px/frame, got \"" +
                     std::string(line) + "\""};
    if (!std::isfinite(v) || !(v > 0.0f) || v > TileMap::kMaxBeltSpeed)
        return Error{std::string(where) + ": belt speed " + std::string(rest) +
                     " px/frame is out of range (above 0, at most " +
                     std::to_string(static_cast<int>(TileMap::kMaxBeltSpeed)) + ")"};
    return v;
}

struct AsciiRow {
    std::string_view text;
    float beltSpeed = TileMap::kDefaultBeltSpeed;
    int line = 0; // in the source, from 1
};

} // namespace

Result<TileMap> TileMap::fromAscii(std::string_view text, int tileSize, std::string_view sourceName) {
    std::vector<AsciiRow> rows;
    float speed = kDefaultBeltSpeed;
    LineReader lines(text);
    while (const auto next = lines.next()) {
        const std::string_view line = next->text;
        const std::string where = std::string(sourceName) + ":" + std::to_string(next->number);
        if ((line.empty() && next->last) || (!line.empty() && line.front() == ';')) continue;
        if (line.substr(0, 5) == "@belt") {
            auto v = beltDirective(line, where);
            if (!v) return v.error();
            speed = v.value();
            continue;
        }
        for (std::size_t i = 0; i < line.size(); ++i) {
            TileShape shape{};
            int belt = 0;
            const char c = line[i];
            if (asciiTile(c, shape, belt)) continue;
            std::string shown =
                (c >= 32 && c < 127) ? std::string(1, c) : "byte " + std::to_string(static_cast<unsigned char>(c));
            return Error{where + ":" + std::to_string(i + 1) +
                         ": expected a tile ('#', '.', ' ', '/', '\\', '7', 'r', '<' or '>'), got '" + shown + "'"};
        }
        rows.push_back({line, speed, next->number});
    }
    // Trailing empty rows carry no tiles.
    while (!rows.empty() && rows.back().text.empty()) rows.pop_back();
    if (rows.empty()) return Error{std::string(sourceName) + ": no map rows (only comments or nothing)"};
    std::size_t width = 0, widest = 0;
    for (std::size_t y = 0; y < rows.size(); ++y)
        if (rows[y].text.size() > width) {
            width = rows[y].text.size();
            widest = y;
        }
    if (width == 0) return Error{std::string(sourceName) + ": every map row is empty"};
    // A short row would be padded with empty tiles: one character missing from a wall's row
    // would make a hole in it. Every row gives every tile.
    for (const AsciiRow& r : rows)
        if (r.text.size() != width)
            return Error{std::string(sourceName) + ":" + std::to_string(r.line) + ": row of " +
                         std::to_string(r.text.size()) + " tiles, but line " + std::to_string(rows[widest].line) +
                         " has " + std::to_string(width) + ": every row needs all its tiles ('.' for empty)"};
    if (width > static_cast<std::size_t>(kMaxSide) || rows.size() > static_cast<std::size_t>(kMaxSide))
        return Error{std::string(sourceName) + ": map of " + std::to_string(width) + "x" + std::to_string(rows.size()) +
                     " tiles is too large"};
    auto made = create(static_cast<int>(width), static_cast<int>(rows.size()), tileSize);
    if (!made) return Error{std::string(sourceName) + ": " + made.error().message};
    TileMap map = std::move(made).value();
    for (std::size_t y = 0; y < rows.size(); ++y)
        for (std::size_t x = 0; x < rows[y].text.size(); ++x) {
            TileShape shape{};
            int belt = 0;
            asciiTile(rows[y].text[x], shape, belt);
            const int cx = static_cast<int>(x), cy = static_cast<int>(y);
            map.setShape(cx, cy, shape);
            if (belt != 0) (void)map.setBelt(cx, cy, static_cast<float>(belt) * rows[y].beltSpeed);
        }
    return map;
}

bool TileMap::isAsciiTile(char c) {
    TileShape shape{};
    int belt = 0;
    return asciiTile(c, shape, belt);
}

Result<TileMap> TileMap::loadAscii(const std::string& path, int tileSize) {
    auto text = readWholeFile(path, "map");
    if (!text) return text.error();
    return fromAscii(text.value(), tileSize, path);
}

std::string TileMap::toAscii() const {
    std::string out;
    out.reserve(static_cast<std::size_t>(width_ + 1) * static_cast<std::size_t>(height_));
    float speed = kDefaultBeltSpeed;
    for (int y = 0; y < height_; ++y) {
        // A row's belts share one speed in the format; the first belt of the row sets it.
        for (int x = 0; x < width_; ++x) {
            const float v = std::fabs(beltSpeed(x, y));
            if (v == 0.0f) continue;
            if (v != speed) {
                char buf[48];
                std::snprintf(buf, sizeof buf, "@belt %.9g\n", static_cast<double>(v));
                out += buf;
                speed = v;
            }
            break;
        }
        for (int x = 0; x < width_; ++x) out.push_back(asciiChar(shape(x, y), beltSpeed(x, y)));
        out.push_back('\n');
    }
    return out;
}

void TileMap::setShape(int cx, int cy, TileShape shape) {
    if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return;
    if (static_cast<int>(shape) >= kTileShapeCount) return;
    std::uint8_t& t = tiles_[index(cx, cy)];
    const bool hadBelt = belts_.erase(index(cx, cy)) > 0;
    if (t == static_cast<std::uint8_t>(shape)) {
        if (hadBelt) stamp_ = nextStamp();
        return;
    }
    t = static_cast<std::uint8_t>(shape);
    stamp_ = nextStamp();
    const bool isSolid = shape != TileShape::Empty;
    std::uint64_t& r = solidRows_[static_cast<std::size_t>(cy) * solidRowWords_ + static_cast<std::size_t>(cx >> 6)];
    std::uint64_t& c = solidColumns_[static_cast<std::size_t>(cx) * solidColWords_ + static_cast<std::size_t>(cy >> 6)];
    const std::uint64_t rb = std::uint64_t{1} << (cx & 63), cb = std::uint64_t{1} << (cy & 63);
    r = isSolid ? (r | rb) : (r & ~rb);
    c = isSolid ? (c | cb) : (c & ~cb);
    for (int dy = 0; dy <= 1; ++dy)
        for (int dx = 0; dx <= 1; ++dx) updateCorner(cx + dx, cy + dy);
}

float TileMap::beltSpeed(int cx, int cy) const {
    if (belts_.empty() || cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return 0.0f;
    const auto it = belts_.find(index(cx, cy));
    return it == belts_.end() ? 0.0f : it->second;
}

Status TileMap::setBelt(int cx, int cy, float speed) {
    if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_)
        return Error{"belt tile (" + std::to_string(cx) + ", " + std::to_string(cy) + ") is outside the " +
                     std::to_string(width_) + "x" + std::to_string(height_) + " map"};
    if (!std::isfinite(speed) || std::fabs(speed) > kMaxBeltSpeed)
        return Error{"belt speed " + std::to_string(speed) + " px/frame is not finite or over " +
                     std::to_string(static_cast<int>(kMaxBeltSpeed))};
    setShape(cx, cy, TileShape::Full);
    if (speed != 0.0f) {
        belts_[index(cx, cy)] = speed;
        stamp_ = nextStamp();
    }
    return {};
}

std::int64_t TileMap::solidCount() const {
    std::int64_t n = 0;
    for (auto t : tiles_) n += t != 0 ? 1 : 0;
    return n;
}

std::int64_t TileMap::slopeCount() const {
    std::int64_t n = 0;
    for (auto t : tiles_) n += t >= static_cast<std::uint8_t>(TileShape::SlopeBR) ? 1 : 0;
    return n;
}

} // namespace umirope
