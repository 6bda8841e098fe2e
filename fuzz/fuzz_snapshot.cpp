// Fuzzes loadSnapshot (snapshot.hpp) for the float world and the retro (Q16.16, 16-bend ring)
// world. The first byte picks the world type and whether the input is taken as a whole file or
// as a payload that the target wraps in a valid header and checksum (so that the fuzzer reaches
// the payload parser instead of stopping at the checksum). A world that loads must save back to
// the same bytes and survive a few steps.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "umirope/bend_ring.hpp"
#include "umirope/snapshot.hpp"

namespace {

template <class T, class B>
std::vector<std::uint8_t> wrapPayload(const std::uint8_t* data, std::size_t size) {
    return umirope::detail::sealSnapshot<T, B>(data, size);
}

template <class T, class B>
void check(const std::vector<std::uint8_t>& bytes) {
    auto made = umirope::loadSnapshot<T, B>(bytes);
    if (!made) {
        if (made.error().message.empty()) std::abort();
        return;
    }
    auto& world = made.value();
    // A file of the current version loads bit for bit; an older one (version 1) saves as the
    // current version, which must load back to the same bytes again.
    const std::vector<std::uint8_t> saved = umirope::saveSnapshot(world).value();
    std::uint32_t version = 0;
    for (int i = 0; i < 4; ++i) version |= std::uint32_t{bytes[8 + i]} << (8 * i); // after the magic
    if (version == umirope::kSnapshotVersion && saved != bytes) std::abort();
    auto again = umirope::loadSnapshot<T, B>(saved);
    if (!again || umirope::saveSnapshot(again.value()).value() != saved) std::abort();
    if (world.ropeCount() > 64) return; // keep each run short
    world.step(4);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::uint8_t mode = data[0];
    ++data;
    --size;
    using Ring = umirope::BendRing<umirope::Bend<umirope::Fixed>, umirope::kRetroBends>;
    const bool retro = mode & 1;
    const bool wrap = mode & 2;
    if (retro) {
        check<umirope::Fixed, Ring>(wrap ? wrapPayload<umirope::Fixed, Ring>(data, size)
                                         : std::vector<std::uint8_t>(data, data + size));
    } else {
        using Deque = std::deque<umirope::Bend<float>>;
        check<float, Deque>(wrap ? wrapPayload<float, Deque>(data, size)
                                 : std::vector<std::uint8_t>(data, data + size));
    }
    return 0;
}
