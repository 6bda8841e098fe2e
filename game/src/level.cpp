// Level loading: Tiled JSON (.tmj) and the ASCII fallback. Every error names the source and
// what is wrong; malformed input never throws out of here.
#include "umirope_game/level.hpp"
#include "umirope/detail/lines.hpp"
#include "umirope/detail/read_file.hpp"
#include "umirope/limits.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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
constexpr double kMaxLevelNumber = kCoordinateLimit;

// Reads a finite number member, at most 2^24 in size. A missing member gives `fallback` when
// one is allowed.
Result<double> number(const json& obj, const char* key, const std::string& where, const double* fallback = nullptr) {
    auto it = obj.find(key);
    if (it == obj.end()) {
        if (fallback) return *fallback;
        return Error{where + ": missing \"" + key + "\""};
    }
    if (!it->is_number()) return Error{where + ": \"" + key + "\" must be a number, got " + typeName(*it)};
    const double v = it->get<double>();
    if (!std::isfinite(v)) return Error{where + ": \"" + key + "\" is not finite"};
    if (std::fabs(v) > kMaxLevelNumber)
        return Error{where + ": \"" + key + "\" = " + shownNumber(v) + " is out of range (at most " +
                     coordinateLimitText() + " in size)"};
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
        return Error{where + ": property \"" + name + "\" = " + shownNumber(d) + " is out of range (at most " +
                     coordinateLimitText() + " in size)"};
    return d;
}

Result<bool> boolProperty(const json& obj, const std::string& name, bool fallback, const std::string& where) {
    const json* v = property(obj, name);
    if (!v) return fallback;
    if (!v->is_boolean())
        return Error{where + ": property \"" + name + "\" must be true or false, got " + typeName(*v)};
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

// Tiled, step by step, in the order the checks have always run (so each input keeps its
// message): the map's header, the tilesets, the tile layer, the objects.

// Which global tile ids are solid, from the tilesets' `solid` properties, and the shapes and
// belt speeds their `shape` and `conveyor` properties give.
struct SolidTiles {
    std::set<std::uint32_t> ids;               ///< gids whose tile has `solid` = true
    bool anyProperty = false;                  ///< some tile has the property; if none has, every tile is solid
    std::map<std::uint32_t, TileShape> shapes; ///< gids with a `shape` (solid whatever `solid` says)
    std::map<std::uint32_t, float> conveyors;  ///< gids with a non-zero `conveyor`, px/frame (full tiles)
    bool solid(std::uint32_t gid) const {
        if (shapes.count(gid) != 0 || conveyors.count(gid) != 0) return true;
        return anyProperty ? ids.count(gid) != 0 : true;
    }
    TileShape shape(std::uint32_t gid) const {
        const auto it = shapes.find(gid);
        return it == shapes.end() ? TileShape::Full : it->second;
    }
    float conveyor(std::uint32_t gid) const {
        const auto it = conveyors.find(gid);
        return it == conveyors.end() ? 0.0f : it->second;
    }
};

// The value of a tile's `shape` property.
Result<TileShape> shapeNamed(const json& v, const std::string& where) {
    static const std::pair<const char*, TileShape> kNames[] = {{"full", TileShape::Full},
                                                               {"slope_br", TileShape::SlopeBR},
                                                               {"slope_bl", TileShape::SlopeBL},
                                                               {"slope_tr", TileShape::SlopeTR},
                                                               {"slope_tl", TileShape::SlopeTL}};
    std::string shown = typeName(v);
    if (v.is_string()) {
        const std::string& value = v.get_ref<const std::string&>();
        for (const auto& [name, shape] : kNames)
            if (value == name) return shape;
        shown = '"';
        shown.append(value).push_back('"');
    }
    return Error{where + ": property \"shape\" is " + shown +
                 "; expected \"full\", \"slope_br\" (◢), \"slope_bl\" (◣), \"slope_tr\" (◥) or \"slope_tl\" (◤)"};
}

// A tile's `shape` and `conveyor` properties, into solid.
Status readTileShape(const json& t, std::uint32_t gid, const std::string& where, SolidTiles& solid) {
    if (const json* v = property(t, "shape")) {
        auto shape = shapeNamed(*v, where);
        if (!shape) return shape.error();
        solid.shapes[gid] = shape.value();
    }
    if (const json* v = property(t, "conveyor")) {
        if (!v->is_number())
            return Error{where + ": property \"conveyor\" must be a number (px/frame, + right), got " + typeName(*v)};
        const double speed = v->get<double>();
        if (!std::isfinite(speed) || std::fabs(speed) > static_cast<double>(TileMap::kMaxBeltSpeed))
            return Error{where + ": property \"conveyor\" = " + shownNumber(speed) +
                         " px/frame is not finite or over " + std::to_string(static_cast<int>(TileMap::kMaxBeltSpeed))};
        if (solid.shape(gid) != TileShape::Full)
            return Error{where + ": a conveyor is a full tile, but its \"shape\" is a slope"};
        if (speed != 0.0) solid.conveyors[gid] = static_cast<float>(speed);
    }
    return {};
}

// The parsed JSON of a Tiled map, which must be an object.
Result<json> parseRoot(std::string_view text, const std::string& src) {
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        return Error{src + ": not valid JSON (" + std::string(e.what()) + ")"};
    }
    if (!root.is_object()) return Error{src + ": a Tiled map must be a JSON object, got " + typeName(root)};
    return root;
}

// The empty map the header describes: orthogonal, finite, square tiles.
Result<TileMap> readMapHeader(const json& root, const std::string& src) {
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
        return Error{src + ": tiles must be square, got " + std::to_string(tw.value()) + "x" +
                     std::to_string(th.value()) + " px"};
    auto made = TileMap::create(width.value(), height.value(), tw.value());
    if (!made) return Error{src + ": " + made.error().message};
    return std::move(made).value();
}

// One embedded tileset's `solid` tiles, added to solid.
Status readTileset(const json& set, const std::string& where, SolidTiles& solid) {
    if (!set.is_object()) return Error{where + " must be an object"};
    if (set.contains("source"))
        return Error{where + " is external (\"" + stringMember(set, "source") +
                     "\"); embed it (Map > Embed Tilesets) so the map is one file"};
    auto first = integer(set, "firstgid", where, 1, 0x0FFFFFFF);
    if (!first) return first.error();
    auto tiles = set.find("tiles");
    if (tiles == set.end()) return {};
    if (!tiles->is_array()) return Error{where + ": \"tiles\" must be an array"};
    for (const auto& t : *tiles) {
        if (!t.is_object()) return Error{where + ": every entry of \"tiles\" must be an object"};
        const json* flag = property(t, "solid");
        if (!flag && !property(t, "shape") && !property(t, "conveyor")) continue;
        auto id = integer(t, "id", where + " tile", 0, 0x0FFFFFFF);
        if (!id) return id.error();
        const auto gid = static_cast<std::uint32_t>(first.value()) + static_cast<std::uint32_t>(id.value());
        if (Status read = readTileShape(t, gid, where + " tile " + std::to_string(id.value()), solid); !read)
            return read;
        if (!flag) continue;
        if (!flag->is_boolean())
            return Error{where + " tile " + std::to_string(id.value()) + ": property \"solid\" must be a bool"};
        solid.anyProperty = true;
        if (flag->get<bool>())
            solid.ids.insert(static_cast<std::uint32_t>(first.value()) + static_cast<std::uint32_t>(id.value()));
    }
    return {};
}

Result<SolidTiles> readTilesets(const json& root, const std::string& src) {
    SolidTiles solid;
    auto ts = root.find("tilesets");
    if (ts == root.end()) return solid;
    if (!ts->is_array()) return Error{src + ": \"tilesets\" must be an array, got " + typeName(*ts)};
    for (std::size_t i = 0; i < ts->size(); ++i)
        if (Status read = readTileset((*ts)[i], src + ": tileset " + std::to_string(i), solid); !read)
            return read.error();
    return solid;
}

// Every layer in file order, group layers opened.
Result<std::vector<const json*>> readLayers(const json& root, const std::string& src) {
    auto layersIt = root.find("layers");
    if (layersIt == root.end()) return Error{src + ": missing \"layers\""};
    if (!layersIt->is_array()) return Error{src + ": \"layers\" must be an array, got " + typeName(*layersIt)};
    std::vector<const json*> layers;
    flattenLayers(*layersIt, layers);
    return layers;
}

// The layer holding the scenery: the first tile layer, or the one named "solid".
Result<const json*> findTileLayer(const std::vector<const json*>& layers, const std::string& src) {
    const json* tileLayer = nullptr;
    for (const json* l : layers)
        if (stringMember(*l, "type") == "tilelayer" && (!tileLayer || stringMember(*l, "name") == "solid"))
            tileLayer = l;
    if (!tileLayer) return Error{src + ": missing layer: no tile layer (\"type\": \"tilelayer\") holds the scenery"};
    return tileLayer;
}

// The tile ids of CSV data: an array of whole numbers of at most 32 bits.
Result<std::vector<std::uint32_t>> gidsFromArray(const json& data, const std::string& where) {
    std::vector<std::uint32_t> gids;
    gids.reserve(data.size());
    for (std::size_t i = 0; i < data.size(); ++i) {
        const json& v = data[i];
        if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
            return Error{where + ": data[" + std::to_string(i) + "] must be a tile id (whole number >= 0), got " +
                         (v.is_number() ? v.dump() : typeName(v))};
        const auto g = v.get<unsigned long long>();
        if (g > 0xFFFFFFFFull) return Error{where + ": data[" + std::to_string(i) + "] is over 32 bits"};
        gids.push_back(static_cast<std::uint32_t>(g));
    }
    return gids;
}

// The tile ids of uncompressed base64 data: little-endian 32-bit words.
Result<std::vector<std::uint32_t>> gidsFromBase64(const json& layer, const json& data, const std::string& where) {
    const std::string enc = stringMember(layer, "encoding");
    if (enc != "base64") return Error{where + ": string data needs \"encoding\": \"base64\""};
    const std::string comp = stringMember(layer, "compression");
    if (!comp.empty())
        return Error{where + ": compression \"" + comp + "\" is not supported; save with CSV or uncompressed base64"};
    auto bytes = base64(data.get<std::string>(), where);
    if (!bytes) return bytes.error();
    const auto& b = bytes.value();
    if (b.size() % 4 != 0) return Error{where + ": base64 data is not a whole number of 32-bit ids"};
    std::vector<std::uint32_t> gids;
    gids.reserve(b.size() / 4);
    for (std::size_t i = 0; i + 3 < b.size(); i += 4)
        gids.push_back(std::uint32_t{b[i]} | (std::uint32_t{b[i + 1]} << 8) | (std::uint32_t{b[i + 2]} << 16) |
                       (std::uint32_t{b[i + 3]} << 24));
    return gids;
}

// The tile layer's data, CSV or base64.
Result<std::vector<std::uint32_t>> readTileData(const json& layer, const std::string& where) {
    auto data = layer.find("data");
    if (data == layer.end()) return Error{where + ": missing \"data\""};
    if (data->is_array()) return gidsFromArray(*data, where);
    if (data->is_string()) return gidsFromBase64(layer, *data, where);
    return Error{where + ": \"data\" must be an array or a base64 string, got " + typeName(*data)};
}

// The tile layer's ids, one per cell of the map, row by row.
Result<std::vector<std::uint32_t>> readTileIds(const json& layer, const TileMap& map, const std::string& where) {
    if (layer.contains("chunks")) return Error{where + " uses chunks (an infinite map); not supported"};
    auto lw = integer(layer, "width", where, 1, TileMap::kMaxSide);
    if (!lw) return lw.error();
    auto lh = integer(layer, "height", where, 1, TileMap::kMaxSide);
    if (!lh) return lh.error();
    const std::string mapSize = std::to_string(map.width()) + "x" + std::to_string(map.height());
    if (lw.value() != map.width() || lh.value() != map.height())
        return Error{where + " is " + std::to_string(lw.value()) + "x" + std::to_string(lh.value()) +
                     " tiles but the map is " + mapSize};
    auto gids = readTileData(layer, where);
    if (!gids) return gids;
    const std::size_t expected = static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height());
    if (gids.value().size() != expected)
        return Error{where + ": data has " + std::to_string(gids.value().size()) + " tiles, expected " +
                     std::to_string(expected) + " (" + mapSize + ")"};
    return gids;
}

// Puts the tile layer into map: solid tiles set, the others listed as decorations.
Status readTileLayer(const json& layer, const SolidTiles& solid, const std::string& src, TileMap& map,
                     std::vector<Vec2<int>>& decorations) {
    const std::string where = src + ": tile layer \"" + stringMember(layer, "name") + "\"";
    auto gids = readTileIds(layer, map, where);
    if (!gids) return gids.error();
    const auto width = static_cast<std::size_t>(map.width());
    for (std::size_t i = 0; i < gids.value().size(); ++i) {
        const std::uint32_t gid = gids.value()[i] & 0x0FFFFFFFu; // drop Tiled's flip and rotation flags
        if (gid == 0) continue;
        const Vec2<int> cell{static_cast<int>(i % width), static_cast<int>(i / width)};
        if (solid.solid(gid)) {
            map.setShape(cell.x, cell.y, solid.shape(gid));
            if (const float v = solid.conveyor(gid); v != 0.0f) {
                if (Status set = map.setBelt(cell.x, cell.y, v); !set) return Error{where + ": " + set.error().message};
            }
        } else
            decorations.push_back(cell);
    }
    return {};
}

// Every object of every object layer, in file order; there must be an object layer.
Result<std::vector<const json*>> collectObjects(const std::vector<const json*>& layers, const std::string& src) {
    std::vector<const json*> objects;
    bool haveObjectLayer = false;
    for (const json* l : layers) {
        if (stringMember(*l, "type") != "objectgroup") continue;
        haveObjectLayer = true;
        auto objs = l->find("objects");
        if (objs == l->end()) continue;
        if (!objs->is_array())
            return Error{src + ": object layer \"" + stringMember(*l, "name") + "\": \"objects\" must be an array"};
        for (const auto& o : *objs) {
            if (!o.is_object()) return Error{src + ": every object must be a JSON object"};
            objects.push_back(&o);
        }
    }
    if (!haveObjectLayer)
        return Error{src +
                     ": missing layer: no object layer (\"type\": \"objectgroup\") with the player start and the goal"};
    return objects;
}

using ObjectsById = std::map<long long, const json*>;

// An object's box in px; a point has no size.
struct ObjectBox {
    float x = 0.0f, y = 0.0f, w = 0.0f, h = 0.0f;
};

Result<ObjectBox> readBox(const json& o, const std::string& where) {
    const double zero = 0.0;
    auto x = number(o, "x", where);
    if (!x) return x.error();
    auto y = number(o, "y", where);
    if (!y) return y.error();
    auto w = number(o, "width", where, &zero);
    if (!w) return w.error();
    auto h = number(o, "height", where, &zero);
    if (!h) return h.error();
    const ObjectBox box{static_cast<float>(x.value()), static_cast<float>(y.value()), static_cast<float>(w.value()),
                        static_cast<float>(h.value())};
    if (box.w < 0.0f || box.h < 0.0f) return Error{where + ": negative width or height"};
    return box;
}

// The waypoints of a platform drawn at `at` whose property `path` names a polyline object: the
// box's top-left starts where it was drawn, and each point moves it by the point's offset from
// the polyline's first point.
Result<std::vector<Vec2<float>>> readPlatformPath(const json& path, Vec2<float> at, const ObjectsById& byId,
                                                  const std::string& src, const std::string& where) {
    if (!path.is_number_integer())
        return Error{where + ": property \"path\" must be the id of a polyline object, got " + typeName(path)};
    auto target = byId.find(path.get<long long>());
    if (target == byId.end())
        return Error{where + ": property \"path\" names object " + path.dump() + ", which does not exist"};
    const json& po = *target->second;
    const std::string pwhere = src + ": path object " + path.dump();
    auto line = po.find("polyline");
    if (line == po.end()) line = po.find("polygon");
    if (line == po.end() || !line->is_array() || line->empty())
        return Error{pwhere + ": must be a polyline with at least one point"};
    auto px = number(po, "x", pwhere);
    if (!px) return px.error();
    auto py = number(po, "y", pwhere);
    if (!py) return py.error();
    const json& first = (*line)[0];
    if (!first.is_object()) return Error{pwhere + ": polyline points must be objects {x, y}"};
    auto fx0 = number(first, "x", pwhere + " point 0");
    if (!fx0) return fx0.error();
    auto fy0 = number(first, "y", pwhere + " point 0");
    if (!fy0) return fy0.error();
    std::vector<Vec2<float>> waypoints;
    for (std::size_t i = 0; i < line->size(); ++i) {
        const json& pt = (*line)[i];
        const std::string ptw = pwhere + " point " + std::to_string(i);
        if (!pt.is_object()) return Error{ptw + ": must be an object {x, y}"};
        auto qx = number(pt, "x", ptw);
        if (!qx) return qx.error();
        auto qy = number(pt, "y", ptw);
        if (!qy) return qy.error();
        waypoints.push_back(
            {at.x + static_cast<float>(qx.value() - fx0.value()), at.y + static_cast<float>(qy.value() - fy0.value())});
    }
    return waypoints;
}

Result<PlatformDef> readPlatform(const json& o, const ObjectBox& box, const ObjectsById& byId, const std::string& src,
                                 const std::string& where) {
    if (!(box.w > 0.0f && box.h > 0.0f)) return Error{where + ": a platform must be a box with a size"};
    PlatformDef p;
    p.size = {box.w, box.h};
    auto speed = numberProperty(o, "speed", 0.5, where);
    if (!speed) return speed.error();
    p.speed = static_cast<float>(speed.value());
    auto loop = boolProperty(o, "loop", false, where);
    if (!loop) return loop.error();
    p.loop = loop.value();
    const json* path = property(o, "path");
    if (!path) {
        p.path.push_back({box.x, box.y}); // a platform that stays put
        return p;
    }
    auto waypoints = readPlatformPath(*path, {box.x, box.y}, byId, src, where);
    if (!waypoints) return waypoints.error();
    p.path = std::move(waypoints).value();
    return p;
}

Result<StalkDef> readStalk(const json& o, const ObjectBox& box, const std::string& where) {
    StalkDef s;
    s.base = {box.x + box.w * 0.5f, box.y + box.h};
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
    return s;
}

// What the objects place: exactly one start and one goal, any platforms and stalks.
struct PlacedObjects {
    bool haveStart = false;
    bool haveGoal = false;
    Vec2<float> start{};
    Rect goal{};
    std::vector<PlatformDef> platforms;
    std::vector<StalkDef> stalks;
};

// Places one object; objects of other kinds (paths, notes) are skipped.
Status placeObject(const json& o, const ObjectsById& byId, const std::string& src, PlacedObjects& placed) {
    const std::string kind = objectKind(o);
    const std::string where = src + ": object " + (o.contains("id") ? o["id"].dump() : std::string("?")) +
                              (kind.empty() ? std::string() : " (" + kind + ")");
    if (kind != "start" && kind != "goal" && kind != "platform" && kind != "stalk") return {};
    auto box = readBox(o, where);
    if (!box) return box.error();
    const ObjectBox& b = box.value();
    if (kind == "start") {
        if (placed.haveStart) return Error{where + ": a second player start (there must be exactly one)"};
        placed.haveStart = true;
        placed.start = {b.x + b.w * 0.5f, b.y + b.h};
    } else if (kind == "goal") {
        if (placed.haveGoal) return Error{where + ": a second goal (there must be exactly one)"};
        if (!(b.w > 0.0f && b.h > 0.0f)) return Error{where + ": the goal must be a box with a size, not a point"};
        placed.haveGoal = true;
        placed.goal = {b.x, b.y, b.w, b.h};
    } else if (kind == "platform") {
        auto p = readPlatform(o, b, byId, src, where);
        if (!p) return p.error();
        placed.platforms.push_back(std::move(p).value());
    } else {
        auto s = readStalk(o, b, where);
        if (!s) return s.error();
        placed.stalks.push_back(s.value());
    }
    return {};
}

Result<PlacedObjects> readObjects(const std::vector<const json*>& layers, const std::string& src) {
    auto objects = collectObjects(layers, src);
    if (!objects) return objects.error();
    ObjectsById byId;
    for (const json* o : objects.value()) {
        auto id = o->find("id");
        if (id != o->end() && id->is_number_integer()) byId[id->get<long long>()] = o;
    }
    PlacedObjects placed;
    for (const json* o : objects.value())
        if (Status put = placeObject(*o, byId, src, placed); !put) return put.error();
    if (!placed.haveStart) return Error{src + ": no player start: add an object of type \"start\" to an object layer"};
    if (!placed.haveGoal) return Error{src + ": no goal: add a box object of type \"goal\" to an object layer"};
    return placed;
}

Result<Level> parseTiledImpl(std::string_view text, std::string_view sourceName) {
    const std::string src(sourceName);
    auto root = parseRoot(text, src);
    if (!root) return root.error();
    auto map = readMapHeader(root.value(), src);
    if (!map) return map.error();
    auto solid = readTilesets(root.value(), src);
    if (!solid) return solid.error();
    auto layers = readLayers(root.value(), src);
    if (!layers) return layers.error();
    auto tileLayer = findTileLayer(layers.value(), src);
    if (!tileLayer) return tileLayer.error();
    std::vector<Vec2<int>> decorations; // non-solid tiles
    if (Status read = readTileLayer(*tileLayer.value(), solid.value(), src, map.value(), decorations); !read)
        return read.error();
    auto placed = readObjects(layers.value(), src);
    if (!placed) return placed.error();
    PlacedObjects& o = placed.value();
    Level level{src,
                std::move(map).value(),
                o.start,
                o.goal,
                std::move(o.platforms),
                std::move(o.stalks),
                std::move(decorations)};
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

namespace {

// --- ASCII ---------------------------------------------------------------------------------

struct AsciiLine {
    std::string text;
    int line = 0; ///< from 1, for messages
};

// The text's map rows and '@' directives; ';' comments, the empty line after a final newline
// and the blank rows at the end are dropped.
struct AsciiLines {
    std::vector<AsciiLine> rows;
    std::vector<AsciiLine> directives;
};

AsciiLines splitAsciiLines(std::string_view text) {
    AsciiLines out;
    LineReader lines(text);
    while (const auto next = lines.next()) {
        std::string line(next->text);
        if (!line.empty() && line[0] == ';') continue;
        if (!line.empty() && line[0] == '@')
            out.directives.push_back({std::move(line), next->number});
        else if (!(next->last && line.empty()))
            out.rows.push_back({std::move(line), next->number});
    }
    while (!out.rows.empty() && out.rows.back().text.find_first_not_of(' ') == std::string::npos) out.rows.pop_back();
    return out;
}

// `@path N x,y x,y ... [speed S] [loop]`: platform N's waypoints, in tiles.
struct PathSpec {
    int platform = -1;
    std::vector<Vec2<float>> points; ///< tiles
    float speed = 0.5f;              ///< px/frame
    bool loop = false;
    int line = 0;
};

// What the directives set: the tile size and the platforms' paths.
struct AsciiDirectives {
    int tileSize = 8; ///< px
    std::vector<PathSpec> paths;
};

Result<Vec2<float>> readWaypoint(const std::string& tok, const std::string& where) {
    const auto comma = tok.find(',');
    if (comma == std::string::npos) return Error{where + ": expected a waypoint x,y in tiles, got \"" + tok + "\""};
    const std::string xs = tok.substr(0, comma), ys = tok.substr(comma + 1);
    char* e1 = nullptr;
    char* e2 = nullptr;
    const float x = std::strtof(xs.c_str(), &e1);
    const float y = std::strtof(ys.c_str(), &e2);
    if (xs.empty() || ys.empty() || *e1 != '\0' || *e2 != '\0' || !std::isfinite(x) || !std::isfinite(y))
        return Error{where + ": waypoint \"" + tok + "\" is not two numbers x,y"};
    return Vec2<float>{x, y};
}

// The words after `@path`.
Result<PathSpec> readPathDirective(std::istringstream& in, const std::string& where, int line) {
    PathSpec ps;
    ps.line = line;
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
            const float speed = std::strtof(v.c_str(), &endp);
            if (endp == v.c_str() || *endp != '\0' || !std::isfinite(speed))
                return Error{where + ": speed \"" + v + "\" is not a number"};
            ps.speed = speed;
        } else {
            auto point = readWaypoint(tok, where);
            if (!point) return point.error();
            ps.points.push_back(point.value());
        }
    }
    if (ps.points.empty()) return Error{where + ": @path needs at least one waypoint x,y"};
    return ps;
}

Result<AsciiDirectives> readDirectives(const std::vector<AsciiLine>& directives, const std::string& src) {
    AsciiDirectives out;
    for (const auto& [d, ln] : directives) {
        const std::string where = src + ":" + std::to_string(ln);
        std::istringstream in(d.substr(1));
        std::string word;
        in >> word;
        if (word == "tile") {
            long long t = 0;
            if (!(in >> t) || t < 1 || t > TileMap::kMaxTileSize)
                return Error{where + ": @tile needs a tile size in px from 1 to " +
                             std::to_string(TileMap::kMaxTileSize)};
            out.tileSize = static_cast<int>(t);
        } else if (word == "belt") {
            continue; // the belt speed of the rows below: TileMap::fromAscii reads it (asciiTerrain)
        } else if (word == "path") {
            auto ps = readPathDirective(in, where, ln);
            if (!ps) return ps.error();
            out.paths.push_back(std::move(ps).value());
        } else {
            return Error{where + ": unknown directive \"@" + word + "\" (expected @path, @tile or @belt)"};
        }
    }
    return out;
}

// What the map's cells place, as they are read row by row.
struct AsciiPlaced {
    bool haveStart = false;
    bool haveGoal = false;
    Vec2<float> start{};
    float gx0 = 0, gy0 = 0, gx1 = 0, gy1 = 0; ///< px, the bounding box of the G cells
    std::vector<PlatformDef> platforms;
    std::vector<StalkDef> stalks;
    std::vector<Vec2<int>> decorations;
};

// Reads the cell at column x of row y (its text `row`) into map and placed.
Status placeCell(const AsciiLine& row, std::size_t x, std::size_t y, const std::string& src, float ts,
                 AsciiPlaced& placed) {
    const std::string& r = row.text;
    const char c = r[x];
    const float fx = static_cast<float>(x) * ts, fy = static_cast<float>(y) * ts;
    auto where = [&] { return src + ":" + std::to_string(row.line) + ":" + std::to_string(x + 1); };
    switch (c) {
    case '~': // decoration: drawn by a renderer, never solid
        placed.decorations.push_back({static_cast<int>(x), static_cast<int>(y)});
        break;
    case 'S':
        if (placed.haveStart) return Error{where() + ": a second player start 'S' (there must be exactly one)"};
        placed.haveStart = true;
        placed.start = {fx + ts * 0.5f, fy + ts};
        break;
    case 'G':
        if (!placed.haveGoal) {
            placed.gx0 = fx, placed.gy0 = fy, placed.gx1 = fx + ts, placed.gy1 = fy + ts;
        } else {
            placed.gx0 = std::min(placed.gx0, fx), placed.gy0 = std::min(placed.gy0, fy);
            placed.gx1 = std::max(placed.gx1, fx + ts), placed.gy1 = std::max(placed.gy1, fy + ts);
        }
        placed.haveGoal = true;
        break;
    case 'P':
        if (x == 0 || r[x - 1] != 'P') { // the first cell of a run: the run is one platform
            std::size_t run = x;
            while (run < r.size() && r[run] == 'P') ++run;
            PlatformDef p;
            p.size = {static_cast<float>(run - x) * ts, ts};
            p.path.push_back({fx, fy});
            placed.platforms.push_back(std::move(p));
        }
        break;
    case 'Y': {
        StalkDef s;
        s.base = {fx + ts * 0.5f, fy + ts};
        placed.stalks.push_back(s);
        break;
    }
    default: {
        if (TileMap::isAsciiTile(c)) break; // scenery: TileMap::fromAscii reads it (asciiTerrain)
        const std::string shown =
            (c >= 32 && c < 127) ? std::string(1, c) : "byte " + std::to_string(static_cast<unsigned char>(c));
        return Error{where() + ": expected one of # . / \\ 7 r < > ~ S G P Y or a space, got '" + shown + "'"};
    }
    }
    return {};
}

// Gives the platforms named by @path their waypoints (tiles to px), speed and loop.
Status applyPaths(const std::vector<PathSpec>& paths, float ts, const std::string& src,
                  std::vector<PlatformDef>& platforms) {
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
    return {};
}

// The scenery of the rows, read by TileMap::fromAscii (one parser for the tile characters and
// `@belt`): the text it is given keeps every line where it was (so its messages give the level's
// line numbers), the rows with the level's own characters (S G P Y ~) as empty tiles, `@belt`
// lines as they are, and every other line a comment.
Result<TileMap> asciiTerrain(std::string_view text, const AsciiLines& lines, int tileSize, const std::string& src) {
    std::size_t width = 0;
    for (const auto& r : lines.rows) width = std::max(width, r.text.size());
    if (width > static_cast<std::size_t>(TileMap::kMaxSide) ||
        lines.rows.size() > static_cast<std::size_t>(TileMap::kMaxSide))
        return Error{src + ": map too large"};
    std::string terrain;
    std::size_t row = 0;
    LineReader reader(text);
    while (const auto next = reader.next()) {
        if (row < lines.rows.size() && lines.rows[row].line == next->number) {
            std::string r = lines.rows[row++].text;
            for (char& c : r)
                if (!TileMap::isAsciiTile(c)) c = '.';
            terrain += r;
        } else if (next->text.substr(0, 5) == "@belt") {
            terrain += next->text;
        } else {
            terrain += ';';
        }
        terrain += '\n';
    }
    auto made = TileMap::fromAscii(terrain, tileSize, src);
    if (!made) return made.error();
    if (made.value().width() != static_cast<int>(width) || made.value().height() != static_cast<int>(lines.rows.size()))
        return Error{src + ": the map rows read as " + std::to_string(made.value().width()) + "x" +
                     std::to_string(made.value().height()) + " tiles, expected " + std::to_string(width) + "x" +
                     std::to_string(lines.rows.size())};
    return made;
}

} // namespace

Result<Level> parseAsciiLevel(std::string_view text, std::string_view sourceName) {
    const std::string src(sourceName);
    const AsciiLines lines = splitAsciiLines(text);
    if (lines.rows.empty()) return Error{src + ": no map rows"};
    auto directives = readDirectives(lines.directives, src);
    if (!directives) return directives.error();
    const float ts = static_cast<float>(directives.value().tileSize);
    AsciiPlaced placed;
    for (std::size_t y = 0; y < lines.rows.size(); ++y)
        for (std::size_t x = 0; x < lines.rows[y].text.size(); ++x)
            if (Status put = placeCell(lines.rows[y], x, y, src, ts, placed); !put) return put.error();
    auto map = asciiTerrain(text, lines, directives.value().tileSize, src);
    if (!map) return map.error();
    if (Status applied = applyPaths(directives.value().paths, ts, src, placed.platforms); !applied)
        return applied.error();
    if (!placed.haveStart) return Error{src + ": no player start: put an 'S' in the map"};
    if (!placed.haveGoal) return Error{src + ": no goal: put a 'G' in the map"};
    Level level{src,
                std::move(map).value(),
                placed.start,
                Rect{placed.gx0, placed.gy0, placed.gx1 - placed.gx0, placed.gy1 - placed.gy0},
                std::move(placed.platforms),
                std::move(placed.stalks),
                std::move(placed.decorations)};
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
