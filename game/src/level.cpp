// Level loading: Tiled JSON (.tmj) and the ASCII fallback. Every error names the source and
// what is wrong; malformed input never throws out of here.
#include "umirope_game/level.hpp"
#include "umirope/lines.hpp"
#include "umirope/read_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace umirope::game {

namespace {

using nlohmann::json;

std::string typeName(const json& j) { return std::string(j.type_name()); }

// Validates what every level needs, whatever the format it came from.
Status validateLevel(const Level& level) {
    const std::string& src = level.name;
    const float ts = static_cast<float>(level.map.tileSize());
    const float wpx = static_cast<float>(level.map.width()) * ts;
    const float hpx = static_cast<float>(level.map.height()) * ts;
    if (!(level.start.x >= 0.0f && level.start.x <= wpx && level.start.y >= 0.0f && level.start.y <= hpx))
        return Error{src + ": the player start (" + std::to_string(level.start.x) + ", " +
                     std::to_string(level.start.y) + ") px is outside the map"};
    if (!(level.goal.w > 0.0f && level.goal.h > 0.0f))
        return Error{src + ": the goal door must have a positive width and height"};
    for (std::size_t i = 0; i < level.platforms.size(); ++i) {
        const auto& p = level.platforms[i];
        if (p.path.empty()) return Error{src + ": platform " + std::to_string(i) + " has no path"};
        if (!(p.size.x > 0.0f && p.size.y > 0.0f))
            return Error{src + ": platform " + std::to_string(i) + " must have a positive width and height"};
        if (!(p.speed >= 0.0f && p.speed <= 64.0f))
            return Error{src + ": platform " + std::to_string(i) + " speed must be in [0, 64] px/frame"};
        for (auto w : p.path)
            if (!std::isfinite(w.x) || !std::isfinite(w.y))
                return Error{src + ": platform " + std::to_string(i) + " has a non-finite waypoint"};
    }
    for (std::size_t i = 0; i < level.stalks.size(); ++i) {
        const auto& s = level.stalks[i];
        if (s.segments < 1 || s.segments > 32)
            return Error{src + ": stalk " + std::to_string(i) + " must have 1 to 32 segments"};
        if (!(s.segmentLength > 0.0f && s.segmentLength <= 64.0f))
            return Error{src + ": stalk " + std::to_string(i) + " segmentLength must be in (0, 64] px"};
        if (!(s.stiffness > 0.0f && s.stiffness <= 1.0f))
            return Error{src + ": stalk " + std::to_string(i) + " stiffness must be in (0, 1]"};
        if (!std::isfinite(s.base.x) || !std::isfinite(s.base.y))
            return Error{src + ": stalk " + std::to_string(i) + " has a non-finite base"};
    }
    return {};
}

// --- Tiled ---------------------------------------------------------------------------------

// A number as an error message shows it (not through an integer type: 1e60 fits none).
std::string shownNumber(double v) {
    char shown[32];
    std::snprintf(shown, sizeof shown, "%.15g", v);
    return shown;
}

// Every number a level holds is a size or position in px, a speed or a count; beyond 2^24 none
// means anything, and converting a double beyond float's range to float is undefined.
constexpr double kMaxLevelNumber = 16777216.0;

// Reads a finite number member, at most 2^24 in size. A missing member gives `fallback` when
// one is allowed.
Result<double> number(const json& obj, const char* key, const std::string& where, const double* fallback = nullptr) {
    auto it = obj.find(key);
    if (it == obj.end()) {
        if (fallback) return *fallback;
        return Error{where + ": missing \"" + key + "\""};
    }
    if (!it->is_number())
        return Error{where + ": \"" + key + "\" must be a number, got " + typeName(*it)};
    const double v = it->get<double>();
    if (!std::isfinite(v)) return Error{where + ": \"" + key + "\" is not finite"};
    if (std::fabs(v) > kMaxLevelNumber)
        return Error{where + ": \"" + key + "\" = " + shownNumber(v) + " is out of range (at most 16777216 in size)"};
    return v;
}

Result<int> integer(const json& obj, const char* key, const std::string& where, int lo, int hi) {
    auto r = number(obj, key, where);
    if (!r) return r.error();
    const double v = r.value();
    if (v != std::floor(v)) return Error{where + ": \"" + key + "\" must be a whole number"};
    if (v < lo || v > hi)
        return Error{where + ": \"" + key + "\" = " + shownNumber(v) + " is out of range [" + std::to_string(lo) +
                     ", " + std::to_string(hi) + "]"};
    return static_cast<int>(v);
}

std::string stringMember(const json& obj, const char* key) {
    auto it = obj.find(key);
    if (it == obj.end() || !it->is_string()) return {};
    return it->get<std::string>();
}

// Finds the custom property `name` (Tiled stores properties as [{name, type, value}]).
const json* property(const json& obj, const std::string& name) {
    auto it = obj.find("properties");
    if (it == obj.end() || !it->is_array()) return nullptr;
    for (const auto& p : *it)
        if (p.is_object() && stringMember(p, "name") == name) {
            auto v = p.find("value");
            if (v != p.end()) return &*v;
        }
    return nullptr;
}

Result<double> numberProperty(const json& obj, const std::string& name, double fallback, const std::string& where) {
    const json* v = property(obj, name);
    if (!v) return fallback;
    if (!v->is_number()) return Error{where + ": property \"" + name + "\" must be a number, got " + typeName(*v)};
    const double d = v->get<double>();
    if (!std::isfinite(d)) return Error{where + ": property \"" + name + "\" is not finite"};
    if (std::fabs(d) > kMaxLevelNumber)
        return Error{where + ": property \"" + name + "\" = " + shownNumber(d) + " is out of range (at most 16777216 in size)"};
    return d;
}

Result<bool> boolProperty(const json& obj, const std::string& name, bool fallback, const std::string& where) {
    const json* v = property(obj, name);
    if (!v) return fallback;
    if (!v->is_boolean()) return Error{where + ": property \"" + name + "\" must be true or false, got " + typeName(*v)};
    return v->get<bool>();
}

Result<std::vector<std::uint8_t>> base64(std::string_view s, const std::string& where) {
    auto val = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::vector<std::uint8_t> out;
    std::uint32_t acc = 0;
    int bits = 0;
    for (char c : s) {
        if (c == '=' || c == '\n' || c == '\r' || c == ' ') continue;
        const int v = val(c);
        if (v < 0) return Error{where + ": tile data is not valid base64"};
        acc = (acc << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xFFu));
        }
    }
    return out;
}

// Collects layers in file order, looking inside group layers.
void flattenLayers(const json& layers, std::vector<const json*>& out) {
    for (const auto& l : layers) {
        if (!l.is_object()) continue;
        if (stringMember(l, "type") == "group") {
            auto it = l.find("layers");
            if (it != l.end() && it->is_array()) flattenLayers(*it, out);
        } else {
            out.push_back(&l);
        }
    }
}

std::string objectKind(const json& o) {
    std::string k = stringMember(o, "type");
    if (k.empty()) k = stringMember(o, "class");
    if (k.empty()) k = stringMember(o, "name");
    std::transform(k.begin(), k.end(), k.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return k;
}

} // namespace

namespace {
Result<Level> parseTiledImpl(std::string_view text, std::string_view sourceName) {
    const std::string src(sourceName);
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        return Error{src + ": not valid JSON (" + std::string(e.what()) + ")"};
    }
    if (!root.is_object()) return Error{src + ": a Tiled map must be a JSON object, got " + typeName(root)};
    const std::string orientation = stringMember(root, "orientation");
    if (!orientation.empty() && orientation != "orthogonal")
        return Error{src + ": orientation \"" + orientation + "\" is not supported (only orthogonal)"};
    if (auto inf = root.find("infinite"); inf != root.end() && inf->is_boolean() && inf->get<bool>())
        return Error{src + ": infinite maps are not supported (untick Map > Map Properties > Infinite)"};
    auto width = integer(root, "width", src, 1, TileMap::kMaxSide);
    if (!width) return width.error();
    auto height = integer(root, "height", src, 1, TileMap::kMaxSide);
    if (!height) return height.error();
    auto tw = integer(root, "tilewidth", src, 1, TileMap::kMaxTileSize);
    if (!tw) return tw.error();
    auto th = integer(root, "tileheight", src, 1, TileMap::kMaxTileSize);
    if (!th) return th.error();
    if (tw.value() != th.value())
        return Error{src + ": tiles must be square, got " + std::to_string(tw.value()) + "x" + std::to_string(th.value()) +
                     " px"};
    auto made = TileMap::create(width.value(), height.value(), tw.value());
    if (!made) return Error{src + ": " + made.error().message};
    TileMap map = std::move(made).value();

    std::vector<Vec2<int>> decorations; // non-solid tiles

    // Tilesets: which global tile ids are solid.
    std::set<std::uint32_t> solidIds;
    bool anySolidProperty = false;
    if (auto ts = root.find("tilesets"); ts != root.end()) {
        if (!ts->is_array()) return Error{src + ": \"tilesets\" must be an array, got " + typeName(*ts)};
        for (std::size_t i = 0; i < ts->size(); ++i) {
            const json& set = (*ts)[i];
            const std::string where = src + ": tileset " + std::to_string(i);
            if (!set.is_object()) return Error{where + " must be an object"};
            if (set.contains("source"))
                return Error{where + " is external (\"" + stringMember(set, "source") +
                             "\"); embed it (Map > Embed Tilesets) so the map is one file"};
            auto first = integer(set, "firstgid", where, 1, 0x0FFFFFFF);
            if (!first) return first.error();
            auto tiles = set.find("tiles");
            if (tiles == set.end()) continue;
            if (!tiles->is_array()) return Error{where + ": \"tiles\" must be an array"};
            for (const auto& t : *tiles) {
                if (!t.is_object()) return Error{where + ": every entry of \"tiles\" must be an object"};
                const json* solid = property(t, "solid");
                if (!solid) continue;
                auto id = integer(t, "id", where + " tile", 0, 0x0FFFFFFF);
                if (!id) return id.error();
                if (!solid->is_boolean())
                    return Error{where + " tile " + std::to_string(id.value()) + ": property \"solid\" must be a bool"};
                anySolidProperty = true;
                if (solid->get<bool>())
                    solidIds.insert(static_cast<std::uint32_t>(first.value()) + static_cast<std::uint32_t>(id.value()));
            }
        }
    }

    auto layersIt = root.find("layers");
    if (layersIt == root.end()) return Error{src + ": missing \"layers\""};
    if (!layersIt->is_array()) return Error{src + ": \"layers\" must be an array, got " + typeName(*layersIt)};
    std::vector<const json*> layers;
    flattenLayers(*layersIt, layers);

    const json* tileLayer = nullptr;
    int tileLayers = 0;
    for (const json* l : layers)
        if (stringMember(*l, "type") == "tilelayer") {
            ++tileLayers;
            if (!tileLayer || stringMember(*l, "name") == "solid") tileLayer = l;
        }
    if (!tileLayer) return Error{src + ": missing layer: no tile layer (\"type\": \"tilelayer\") holds the scenery"};
    {
        const std::string where = src + ": tile layer \"" + stringMember(*tileLayer, "name") + "\"";
        if (tileLayer->contains("chunks")) return Error{where + " uses chunks (an infinite map); not supported"};
        auto lw = integer(*tileLayer, "width", where, 1, TileMap::kMaxSide);
        if (!lw) return lw.error();
        auto lh = integer(*tileLayer, "height", where, 1, TileMap::kMaxSide);
        if (!lh) return lh.error();
        if (lw.value() != width.value() || lh.value() != height.value())
            return Error{where + " is " + std::to_string(lw.value()) + "x" + std::to_string(lh.value()) +
                         " tiles but the map is " + std::to_string(width.value()) + "x" + std::to_string(height.value())};
        const std::size_t expected = static_cast<std::size_t>(width.value()) * static_cast<std::size_t>(height.value());
        std::vector<std::uint32_t> gids;
        gids.reserve(expected);
        auto data = tileLayer->find("data");
        if (data == tileLayer->end()) return Error{where + ": missing \"data\""};
        if (data->is_array()) {
            for (std::size_t i = 0; i < data->size(); ++i) {
                const json& v = (*data)[i];
                if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
                    return Error{where + ": data[" + std::to_string(i) + "] must be a tile id (whole number >= 0), got " +
                                 (v.is_number() ? v.dump() : typeName(v))};
                const auto g = v.get<unsigned long long>();
                if (g > 0xFFFFFFFFull) return Error{where + ": data[" + std::to_string(i) + "] is over 32 bits"};
                gids.push_back(static_cast<std::uint32_t>(g));
            }
        } else if (data->is_string()) {
            const std::string enc = stringMember(*tileLayer, "encoding");
            if (enc != "base64") return Error{where + ": string data needs \"encoding\": \"base64\""};
            const std::string comp = stringMember(*tileLayer, "compression");
            if (!comp.empty())
                return Error{where + ": compression \"" + comp + "\" is not supported; save with CSV or uncompressed base64"};
            auto bytes = base64(data->get<std::string>(), where);
            if (!bytes) return bytes.error();
            if (bytes.value().size() % 4 != 0) return Error{where + ": base64 data is not a whole number of 32-bit ids"};
            for (std::size_t i = 0; i + 3 < bytes.value().size(); i += 4) {
                const auto& b = bytes.value();
                gids.push_back(std::uint32_t{b[i]} | (std::uint32_t{b[i + 1]} << 8) | (std::uint32_t{b[i + 2]} << 16) |
                               (std::uint32_t{b[i + 3]} << 24));
            }
        } else {
            return Error{where + ": \"data\" must be an array or a base64 string, got " + typeName(*data)};
        }
        if (gids.size() != expected)
            return Error{where + ": data has " + std::to_string(gids.size()) + " tiles, expected " + std::to_string(expected) +
                         " (" + std::to_string(width.value()) + "x" + std::to_string(height.value()) + ")"};
        for (std::size_t i = 0; i < gids.size(); ++i) {
            const std::uint32_t gid = gids[i] & 0x0FFFFFFFu; // drop Tiled's flip and rotation flags
            if (gid == 0) continue;
            const bool solid = anySolidProperty ? solidIds.count(gid) != 0 : true;
            const Vec2<int> cell{static_cast<int>(i % static_cast<std::size_t>(width.value())),
                                 static_cast<int>(i / static_cast<std::size_t>(width.value()))};
            if (solid) map.setSolid(cell.x, cell.y, true);
            else decorations.push_back(cell);
        }
    }
    (void)tileLayers;

    // Objects.
    std::vector<const json*> objects;
    bool haveObjectLayer = false;
    for (const json* l : layers) {
        if (stringMember(*l, "type") != "objectgroup") continue;
        haveObjectLayer = true;
        auto objs = l->find("objects");
        if (objs == l->end()) continue;
        if (!objs->is_array()) return Error{src + ": object layer \"" + stringMember(*l, "name") + "\": \"objects\" must be an array"};
        for (const auto& o : *objs) {
            if (!o.is_object()) return Error{src + ": every object must be a JSON object"};
            objects.push_back(&o);
        }
    }
    if (!haveObjectLayer)
        return Error{src + ": missing layer: no object layer (\"type\": \"objectgroup\") with the player start and the goal"};
    std::map<long long, const json*> byId;
    for (const json* o : objects) {
        auto id = o->find("id");
        if (id != o->end() && id->is_number_integer()) byId[id->get<long long>()] = o;
    }

    bool haveStart = false, haveGoal = false;
    Vec2<float> start{};
    Rect goal{};
    std::vector<PlatformDef> platforms;
    std::vector<StalkDef> stalks;
    const double zero = 0.0;
    for (const json* op : objects) {
        const json& o = *op;
        const std::string kind = objectKind(o);
        const std::string where = src + ": object " + (o.contains("id") ? o["id"].dump() : std::string("?")) +
                                  (kind.empty() ? std::string() : " (" + kind + ")");
        if (kind != "start" && kind != "goal" && kind != "platform" && kind != "stalk") continue; // paths, notes
        auto x = number(o, "x", where);
        if (!x) return x.error();
        auto y = number(o, "y", where);
        if (!y) return y.error();
        auto w = number(o, "width", where, &zero);
        if (!w) return w.error();
        auto h = number(o, "height", where, &zero);
        if (!h) return h.error();
        const float fx = static_cast<float>(x.value()), fy = static_cast<float>(y.value());
        const float fw = static_cast<float>(w.value()), fh = static_cast<float>(h.value());
        if (fw < 0.0f || fh < 0.0f) return Error{where + ": negative width or height"};
        if (kind == "start") {
            if (haveStart) return Error{where + ": a second player start (there must be exactly one)"};
            haveStart = true;
            start = {fx + fw * 0.5f, fy + fh};
        } else if (kind == "goal") {
            if (haveGoal) return Error{where + ": a second goal (there must be exactly one)"};
            if (!(fw > 0.0f && fh > 0.0f)) return Error{where + ": the goal must be a box with a size, not a point"};
            haveGoal = true;
            goal = {fx, fy, fw, fh};
        } else if (kind == "platform") {
            if (!(fw > 0.0f && fh > 0.0f)) return Error{where + ": a platform must be a box with a size"};
            PlatformDef p;
            p.size = {fw, fh};
            auto speed = numberProperty(o, "speed", 0.5, where);
            if (!speed) return speed.error();
            p.speed = static_cast<float>(speed.value());
            auto loop = boolProperty(o, "loop", false, where);
            if (!loop) return loop.error();
            p.loop = loop.value();
            const json* path = property(o, "path");
            if (!path) {
                p.path.push_back({fx, fy}); // a platform that stays put
            } else {
                if (!path->is_number_integer())
                    return Error{where + ": property \"path\" must be the id of a polyline object, got " + typeName(*path)};
                auto target = byId.find(path->get<long long>());
                if (target == byId.end())
                    return Error{where + ": property \"path\" names object " + path->dump() + ", which does not exist"};
                const json& po = *target->second;
                const std::string pwhere = src + ": path object " + path->dump();
                auto line = po.find("polyline");
                if (line == po.end()) line = po.find("polygon");
                if (line == po.end() || !line->is_array() || line->empty())
                    return Error{pwhere + ": must be a polyline with at least one point"};
                auto px = number(po, "x", pwhere);
                if (!px) return px.error();
                auto py = number(po, "y", pwhere);
                if (!py) return py.error();
                // The box's top-left starts where it was drawn; each path point moves it by the
                // point's offset from the polyline's first point.
                const json& first = (*line)[0];
                if (!first.is_object()) return Error{pwhere + ": polyline points must be objects {x, y}"};
                auto fx0 = number(first, "x", pwhere + " point 0");
                if (!fx0) return fx0.error();
                auto fy0 = number(first, "y", pwhere + " point 0");
                if (!fy0) return fy0.error();
                for (std::size_t i = 0; i < line->size(); ++i) {
                    const json& pt = (*line)[i];
                    const std::string ptw = pwhere + " point " + std::to_string(i);
                    if (!pt.is_object()) return Error{ptw + ": must be an object {x, y}"};
                    auto qx = number(pt, "x", ptw);
                    if (!qx) return qx.error();
                    auto qy = number(pt, "y", ptw);
                    if (!qy) return qy.error();
                    p.path.push_back({fx + static_cast<float>(qx.value() - fx0.value()),
                                      fy + static_cast<float>(qy.value() - fy0.value())});
                }
            }
            platforms.push_back(std::move(p));
        } else if (kind == "stalk") {
            StalkDef s;
            s.base = {fx + fw * 0.5f, fy + fh};
            auto seg = numberProperty(o, "segments", 4, where);
            if (!seg) return seg.error();
            if (seg.value() != std::floor(seg.value()) || seg.value() < 1 || seg.value() > 32)
                return Error{where + ": property \"segments\" must be a whole number from 1 to 32"};
            s.segments = static_cast<int>(seg.value());
            auto len = numberProperty(o, "segmentLength", 4.0, where);
            if (!len) return len.error();
            s.segmentLength = static_cast<float>(len.value());
            auto k = numberProperty(o, "stiffness", 0.08, where);
            if (!k) return k.error();
            s.stiffness = static_cast<float>(k.value());
            stalks.push_back(s);
        }
    }
    if (!haveStart) return Error{src + ": no player start: add an object of type \"start\" to an object layer"};
    if (!haveGoal) return Error{src + ": no goal: add a box object of type \"goal\" to an object layer"};
    Level level{src, std::move(map), start, goal, std::move(platforms), std::move(stalks), std::move(decorations)};
    if (Status checked = validateLevel(level); !checked) return checked.error();
    return level;
}

} // namespace

Result<Level> parseTiledLevel(std::string_view text, std::string_view sourceName) {
    // Every read checks its type first; this only guards against a slip in those checks.
    try {
        return parseTiledImpl(text, sourceName);
    } catch (const nlohmann::json::exception& e) {
        return Error{std::string(sourceName) + ": unexpected JSON content (" + e.what() + ")"};
    }
}

Result<Level> parseAsciiLevel(std::string_view text, std::string_view sourceName) {
    const std::string src(sourceName);
    struct Row {
        std::string cells;
        int line;
    };
    std::vector<Row> rows;
    std::vector<std::pair<std::string, int>> directives;
    LineReader lines(text);
    while (const auto next = lines.next()) {
        const std::string line(next->text);
        const int lineNo = next->number;
        const bool last = next->last;
        if (!line.empty() && line[0] == ';') {
        } else if (!line.empty() && line[0] == '@') {
            directives.emplace_back(line, lineNo);
        } else if (!(last && line.empty())) {
            rows.push_back({line, lineNo});
        }
    }
    while (!rows.empty() && rows.back().cells.find_first_not_of(' ') == std::string::npos) rows.pop_back();
    if (rows.empty()) return Error{src + ": no map rows"};

    int tileSize = 8;
    struct PathSpec {
        int platform;
        std::vector<Vec2<float>> points;
        float speed;
        bool loop;
        int line;
    };
    std::vector<PathSpec> paths;
    for (const auto& [d, ln] : directives) {
        const std::string where = src + ":" + std::to_string(ln);
        std::istringstream in(d.substr(1));
        std::string word;
        in >> word;
        if (word == "tile") {
            long long t = 0;
            if (!(in >> t) || t < 1 || t > TileMap::kMaxTileSize)
                return Error{where + ": @tile needs a tile size in px from 1 to " + std::to_string(TileMap::kMaxTileSize)};
            tileSize = static_cast<int>(t);
        } else if (word == "path") {
            PathSpec ps{-1, {}, 0.5f, false, ln};
            long long n = -1;
            if (!(in >> n) || n < 0 || n > 100000) return Error{where + ": @path needs a platform number first"};
            ps.platform = static_cast<int>(n);
            std::string tok;
            while (in >> tok) {
                if (tok == "loop") {
                    ps.loop = true;
                } else if (tok == "speed") {
                    std::string v;
                    if (!(in >> v)) return Error{where + ": speed needs a value in px/frame"};
                    char* endp = nullptr;
                    const float s = std::strtof(v.c_str(), &endp);
                    if (endp == v.c_str() || *endp != '\0' || !std::isfinite(s))
                        return Error{where + ": speed \"" + v + "\" is not a number"};
                    ps.speed = s;
                } else {
                    const auto comma = tok.find(',');
                    char* e1 = nullptr;
                    char* e2 = nullptr;
                    if (comma == std::string::npos) return Error{where + ": expected a waypoint x,y in tiles, got \"" + tok + "\""};
                    const std::string xs = tok.substr(0, comma), ys = tok.substr(comma + 1);
                    const float x = std::strtof(xs.c_str(), &e1);
                    const float y = std::strtof(ys.c_str(), &e2);
                    if (xs.empty() || ys.empty() || *e1 != '\0' || *e2 != '\0' || !std::isfinite(x) || !std::isfinite(y))
                        return Error{where + ": waypoint \"" + tok + "\" is not two numbers x,y"};
                    ps.points.push_back({x, y});
                }
            }
            if (ps.points.empty()) return Error{where + ": @path needs at least one waypoint x,y"};
            paths.push_back(std::move(ps));
        } else {
            return Error{where + ": unknown directive \"@" + word + "\" (expected @path or @tile)"};
        }
    }

    std::size_t width = 0;
    for (const auto& r : rows) width = std::max(width, r.cells.size());
    if (width > static_cast<std::size_t>(TileMap::kMaxSide) || rows.size() > static_cast<std::size_t>(TileMap::kMaxSide))
        return Error{src + ": map too large"};
    auto made = TileMap::create(static_cast<int>(width), static_cast<int>(rows.size()), tileSize);
    if (!made) return Error{src + ": " + made.error().message};
    TileMap map = std::move(made).value();
    const float ts = static_cast<float>(tileSize);
    bool haveStart = false, haveGoal = false;
    Vec2<float> start{};
    float gx0 = 0, gy0 = 0, gx1 = 0, gy1 = 0;
    std::vector<PlatformDef> platforms;
    std::vector<StalkDef> stalks;
    std::vector<Vec2<int>> decorations;
    for (std::size_t y = 0; y < rows.size(); ++y) {
        const std::string& r = rows[y].cells;
        for (std::size_t x = 0; x < r.size(); ++x) {
            const char c = r[x];
            const float fx = static_cast<float>(x) * ts, fy = static_cast<float>(y) * ts;
            const std::string where = src + ":" + std::to_string(rows[y].line) + ":" + std::to_string(x + 1);
            switch (c) {
            case '#': map.setSolid(static_cast<int>(x), static_cast<int>(y), true); break;
            case '~': // decoration: drawn by a renderer, never solid
                decorations.push_back({static_cast<int>(x), static_cast<int>(y)});
                break;
            case '.':
            case ' ': break;
            case 'S':
                if (haveStart) return Error{where + ": a second player start 'S' (there must be exactly one)"};
                haveStart = true;
                start = {fx + ts * 0.5f, fy + ts};
                break;
            case 'G':
                if (!haveGoal) {
                    gx0 = fx, gy0 = fy, gx1 = fx + ts, gy1 = fy + ts;
                } else {
                    gx0 = std::min(gx0, fx), gy0 = std::min(gy0, fy);
                    gx1 = std::max(gx1, fx + ts), gy1 = std::max(gy1, fy + ts);
                }
                haveGoal = true;
                break;
            case 'P':
                if (x == 0 || r[x - 1] != 'P') {
                    std::size_t run = x;
                    while (run < r.size() && r[run] == 'P') ++run;
                    PlatformDef p;
                    p.size = {static_cast<float>(run - x) * ts, ts};
                    p.path.push_back({fx, fy});
                    platforms.push_back(std::move(p));
                }
                break;
            case 'Y': {
                StalkDef s;
                s.base = {fx + ts * 0.5f, fy + ts};
                stalks.push_back(s);
                break;
            }
            default: {
                const std::string shown = (c >= 32 && c < 127) ? std::string(1, c)
                                                                : "byte " + std::to_string(static_cast<unsigned char>(c));
                return Error{where + ": expected one of # . ~ S G P Y or a space, got '" + shown + "'"};
            }
            }
        }
    }
    for (const auto& ps : paths) {
        const std::string where = src + ":" + std::to_string(ps.line);
        if (ps.platform >= static_cast<int>(platforms.size()))
            return Error{where + ": @path names platform " + std::to_string(ps.platform) + " but the map has " +
                         std::to_string(platforms.size()) + " (numbered from 0 in reading order)"};
        PlatformDef& p = platforms[static_cast<std::size_t>(ps.platform)];
        p.path.clear();
        for (auto w : ps.points) p.path.push_back({w.x * ts, w.y * ts});
        p.speed = ps.speed;
        p.loop = ps.loop;
    }
    if (!haveStart) return Error{src + ": no player start: put an 'S' in the map"};
    if (!haveGoal) return Error{src + ": no goal: put a 'G' in the map"};
    Level level{src,
                std::move(map),
                start,
                Rect{gx0, gy0, gx1 - gx0, gy1 - gy0},
                std::move(platforms),
                std::move(stalks),
                std::move(decorations)};
    if (Status checked = validateLevel(level); !checked) return checked.error();
    return level;
}

Result<Level> loadLevel(const std::string& path) {
    auto read = readWholeFile(path, "level");
    if (!read) return read.error();
    const std::string& text = read.value();
    auto endsWith = [&](std::string_view suffix) {
        return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (endsWith(".tmj") || endsWith(".json")) return parseTiledLevel(text, path);
    return parseAsciiLevel(text, path);
}

} // namespace umirope::game
