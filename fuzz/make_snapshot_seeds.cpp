// Writes the seed corpus of fuzz_snapshot (fuzz/corpus/snapshot/): small float and retro worlds,
// with and without a map, and with moving boxes (one destroyed, one moved, one still, one on a
// velocity, and a moveBox pending), saved after some frames. (The v2_* and v3_* seeds are files
// of those versions, kept from before version 5.) Each seed is the fuzzer's mode
// byte (bit 0: retro world, bit 1: payload only, the target adds header and checksum) and the bytes. Build and run from
// the repository root with the library of any Release build, e.g.:
//   g++ -std=c++20 -Iinclude fuzz/make_snapshot_seeds.cpp build-harden/lib/libumirope.a -o /tmp/seeds && /tmp/seeds
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "umirope/bend_ring.hpp"
#include "umirope/snapshot.hpp"

namespace {

void write(const std::string& name, std::uint8_t mode, const std::vector<std::uint8_t>& file) {
    // Header: 8 magic + 4 version + 1 scalar + 4 capacity + 8 payload size; 8 checksum at the end.
    const std::size_t head = 25;
    std::vector<std::uint8_t> bytes{mode};
    if (mode & 2)
        bytes.insert(bytes.end(), file.begin() + head, file.end() - 8);
    else
        bytes.insert(bytes.end(), file.begin(), file.end());
    std::ofstream(std::string("fuzz/corpus/snapshot/") + name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

template <class W>
W world(bool withMap, bool withBoxes = false) {
    using T = typename W::RopeType::Scalar;
    using S = umirope::ScalarTraits<T>;
    auto cave = umirope::TileMap::create(12, 10).value(); // a floor and one block
    for (int x = 0; x < 12; ++x) cave.setSolid(x, 9, true);
    cave.setSolid(5, 3, true);
    auto made = withMap ? W::create({}, cave) : W::create({});
    if (!made) {
        std::fprintf(stderr, "%s\n", made.error().message.c_str());
        std::exit(1);
    }
    W w = std::move(made).value();
    umirope::RopeDef<T> d;
    d.endA = {S::fromInt(20), S::fromInt(12)};
    d.endB = {S::fromInt(70), S::fromInt(20)};
    d.length = S::fromInt(50);
    d.kindA = umirope::EndKind::Hooked;
    if (auto id = w.createRope(d); !id) {
        std::fprintf(stderr, "%s\n", id.error().message.c_str());
        std::exit(1);
    }
    d.endA = {S::fromInt(60), S::fromInt(8)};
    d.endB = {S::fromInt(90), S::fromInt(40)};
    d.mode = umirope::RopeMode::Rope;
    d.metric = umirope::Metric::Octagonal;
    d.stiffness = S::fromFloat(0.2f);
    if (auto id = w.createRope(d); !id) {
        std::fprintf(stderr, "%s\n", id.error().message.c_str());
        std::exit(1);
    }
    if (!withBoxes) {
        w.step(90);
        return w;
    }
    // A box made and destroyed (a free slot), a lift the first rope lies across moving back and
    // forth, a still box the lift's slot order passes, and a drifting one.
    auto box = [&](float x, float y, float wd, float ht) {
        auto id = w.createBox({{S::fromFloat(x), S::fromFloat(y)}, {S::fromFloat(wd), S::fromFloat(ht)}});
        if (!id) {
            std::fprintf(stderr, "%s\n", id.error().message.c_str());
            std::exit(1);
        }
        return id.value();
    };
    const umirope::BoxId gone = box(8, 56, 8, 8);
    const umirope::BoxId lift = box(30, 30, 16, 8);
    if (!w.destroyBox(gone)) std::exit(1);
    (void)box(80, 8, 8, 8);
    // A box on a velocity (snapshot version 5), and a moveBox left pending at the save.
    const umirope::BoxId drifter = box(96, 40, 8, 8);
    if (!w.setBoxVelocity(drifter, {S::fromFloat(0.25f), S::fromFloat(-0.125f)})) std::exit(1);
    for (int f = 0; f < 90; ++f) {
        const int t = f % 16;
        if (!w.moveBox(lift, {S::fromFloat(30.0f + static_cast<float>(t < 8 ? t : 16 - t)), S::fromInt(30)}))
            std::exit(1);
        w.step();
    }
    if (!w.moveBox(lift, {S::fromInt(31), S::fromInt(30)})) std::exit(1);
    return w;
}

} // namespace

int main() {
    using Retro = umirope::RetroWorld;
    for (bool map : {false, true}) {
        const auto f = umirope::saveSnapshot(world<umirope::World>(map)).value();
        const auto r = umirope::saveSnapshot(world<Retro>(map)).value();
        const std::string tag = map ? "_map" : "_open";
        write("float" + tag, 0, f);
        write("float" + tag + "_payload", 2, f);
        write("retro" + tag, 1, r);
        write("retro" + tag + "_payload", 3, r);
    }
    const auto f = umirope::saveSnapshot(world<umirope::World>(true, true)).value();
    const auto r = umirope::saveSnapshot(world<Retro>(true, true)).value();
    write("float_boxes", 0, f);
    write("float_boxes_payload", 2, f);
    write("retro_boxes", 1, r);
    write("retro_boxes_payload", 3, r);
    std::puts("wrote fuzz/corpus/snapshot/{float,retro}_{open,map,boxes}[_payload]");
    return 0;
}
