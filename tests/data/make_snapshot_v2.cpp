// Wrote tests/data/snapshot_v2_{float,fixed}_500.bin: the determinism scene
// (tests/determinism_scene.hpp) at frame 500, float and Q16.16, saved by the library as it was
// before snapshot version 3 (commit c86c5e6, which wrote version 2). Not built by CMake: it needs
// that commit's sources, e.g.
//   git archive c86c5e6 include src tests/determinism_scene.hpp toolkit/include | tar -x -C /tmp/v2
//   cd /tmp/v2 && g++ -std=c++20 -O2 -Iinclude -Itests -Itoolkit/include \
//       <repo>/tests/data/make_snapshot_v2.cpp src/*.cpp -o gen && ./gen
// It printed: 1632 bytes each, state hashes 9b0201befc434f23 (float) and 3c0bd38c8ce64960 (fixed).
#include <cstdio>
#include <fstream>

#include "determinism_scene.hpp"
#include "umirope/snapshot.hpp"

using namespace umirope;

template <class T>
void write(const char* path) {
    auto w = scene::makeWorld<T>();
    for (int f = 0; f < 500; ++f) scene::stepScript(w);
    const auto bytes = saveSnapshot(w).value();
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    std::printf("%s: %zu bytes, hash %016llx\n", path, bytes.size(), static_cast<unsigned long long>(stateHash(w)));
}

int main() {
    write<float>("snapshot_v2_float_500.bin");
    write<Fixed>("snapshot_v2_fixed_500.bin");
}
