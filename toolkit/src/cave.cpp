#include "umirope_tools/cave.hpp"

#include <cmath>
#include <vector>

namespace umirope {

Result<TileMap> randomCave(std::uint64_t seed, const CaveDef& def) {
    if (!std::isfinite(def.density) || def.density < 0.0 || def.density > 1.0)
        return Error{"cave density must be in [0, 1]"};
    if (def.smoothing < 0 || def.smoothing > 64) return Error{"cave smoothing must be in [0, 64] passes"};
    auto made = TileMap::create(def.width, def.height, def.tileSize);
    if (!made) return made;
    TileMap map = std::move(made).value();
    Random rng(seed);
    const int w = def.width, h = def.height;
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    auto at = [&](int x, int y) -> std::uint8_t& { return cells[static_cast<std::size_t>(y) * w + x]; };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) at(x, y) = rng.uniform() < def.density ? 1 : 0;
    std::vector<std::uint8_t> next(cells.size());
    for (int pass = 0; pass < def.smoothing; ++pass) {
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                int n = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        if (!dx && !dy) continue;
                        const int xx = x + dx, yy = y + dy;
                        n += (xx < 0 || yy < 0 || xx >= w || yy >= h) ? 1 : at(xx, yy);
                    }
                next[static_cast<std::size_t>(y) * w + x] = n >= 5 ? 1 : (n <= 3 ? 0 : at(x, y));
            }
        cells.swap(next);
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool edge = x == 0 || y == 0 || x == w - 1 || y == h - 1;
            map.setSolid(x, y, (def.border && edge) || at(x, y) != 0);
        }
    return map;
}

} // namespace umirope
