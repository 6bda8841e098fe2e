// Prints the fixed-point determinism scene's hash after 10 000 frames, and exits 1 when it is
// not the committed value. Built by tests/hash/compare_compilers.cmake with g++ and clang++ at
// -O0 and -O2 (issue 6: fixed point must be identical across compilers and optimisation).
#include <cstdio>

#include "support/determinism_scene.hpp"

int main() {
    const std::uint64_t h = umirope::scene::runHash<umirope::Fixed>(umirope::scene::kFrames);
    std::printf("%016llx\n", static_cast<unsigned long long>(h));
    return h == umirope::scene::kFixedHash ? 0 : 1;
}
