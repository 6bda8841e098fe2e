#include "umirope_render/gif.hpp"

#include <fstream>

namespace umirope::render {

std::vector<Rgb> standardPalette(const std::vector<Rgb>& extra) {
    std::vector<Rgb> p;
    p.reserve(256);
    for (int r = 0; r < 6; ++r)
        for (int g = 0; g < 6; ++g)
            for (int b = 0; b < 6; ++b)
                p.push_back({static_cast<std::uint8_t>(r * 51), static_cast<std::uint8_t>(g * 51),
                             static_cast<std::uint8_t>(b * 51)});
    for (int i = 0; i < 40; ++i) {
        const auto v = static_cast<std::uint8_t>((i * 255 + 20) / 40);
        p.push_back({v, v, v});
    }
    const std::size_t n = extra.size() < 256 ? extra.size() : 256;
    for (std::size_t i = 0; i < n; ++i) p[256 - n + i] = extra[i];
    return p;
}

namespace {

// Packs codes of varying width, least significant bit first.
class BitWriter {
public:
    explicit BitWriter(std::vector<std::uint8_t>& out) : out_(out) {}
    void put(std::uint32_t code, int bits) {
        acc_ |= code << used_;
        used_ += bits;
        while (used_ >= 8) {
            out_.push_back(static_cast<std::uint8_t>(acc_ & 0xffu));
            acc_ >>= 8;
            used_ -= 8;
        }
    }
    void flush() {
        if (used_ > 0) out_.push_back(static_cast<std::uint8_t>(acc_ & 0xffu));
        acc_ = 0;
        used_ = 0;
    }

private:
    std::vector<std::uint8_t>& out_;
    std::uint32_t acc_ = 0;
    int used_ = 0;
};

void put16(std::vector<std::uint8_t>& out, int v) {
    out.push_back(static_cast<std::uint8_t>(v & 0xff));
    out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xff));
}

} // namespace

std::vector<std::uint8_t> lzwCompress(const std::uint8_t* indices, std::size_t count, int minCodeSize) {
    std::vector<std::uint8_t> out;
    if (minCodeSize < 2) minCodeSize = 2;
    if (minCodeSize > 8) minCodeSize = 8;
    const std::uint32_t clear = 1u << minCodeSize;
    const std::uint32_t end = clear + 1;
    constexpr std::uint32_t kMaxCodes = 4096;
    // child[code * 256 + byte]: the code for string(code) + byte, 0 when absent (0 is never a
    // code made by the dictionary: those start above the end code).
    std::vector<std::uint16_t> child(static_cast<std::size_t>(kMaxCodes) * 256, 0);
    BitWriter bits(out);
    int width = minCodeSize + 1;
    std::uint32_t next = end + 1;
    bits.put(clear, width);
    if (count == 0) {
        bits.put(end, width);
        bits.flush();
        return out;
    }
    std::uint32_t current = indices[0] & (clear - 1);
    for (std::size_t i = 1; i < count; ++i) {
        const std::uint32_t byte = indices[i] & (clear - 1);
        const std::size_t slot = static_cast<std::size_t>(current) * 256 + byte;
        if (child[slot] != 0) {
            current = child[slot];
            continue;
        }
        bits.put(current, width);
        if (next < kMaxCodes) {
            child[slot] = static_cast<std::uint16_t>(next);
            // The decoder widens its codes one code later than the encoder adds them.
            if (next == (1u << width) && width < 12) ++width;
            ++next;
        } else {
            // The dictionary is full: start over so the codes keep adapting to the picture.
            bits.put(clear, width);
            std::fill(child.begin(), child.end(), std::uint16_t{0});
            width = minCodeSize + 1;
            next = end + 1;
        }
        current = byte;
    }
    bits.put(current, width);
    bits.put(end, width);
    bits.flush();
    return out;
}

Result<GifEncoder> GifEncoder::create(int width, int height, std::vector<Rgb> palette) {
    if (width < 1 || width > 65535 || height < 1 || height > 65535)
        return Error{"GIF size " + std::to_string(width) + "x" + std::to_string(height) +
                     " px is out of range (1 to 65535 a side)"};
    if (palette.empty() || palette.size() > 256)
        return Error{"GIF palette has " + std::to_string(palette.size()) + " colours; it needs 1 to 256"};
    GifEncoder g;
    g.width_ = width;
    g.height_ = height;
    g.palette_ = std::move(palette);
    int bitsNeeded = 1;
    while ((1u << bitsNeeded) < g.palette_.size()) ++bitsNeeded;
    g.minCodeSize_ = bitsNeeded < 2 ? 2 : bitsNeeded;
    const int tableBits = bitsNeeded; // the colour table holds 2^tableBits entries
    auto& out = g.bytes_;
    for (char c : {'G', 'I', 'F', '8', '9', 'a'}) out.push_back(static_cast<std::uint8_t>(c));
    put16(out, width);
    put16(out, height);
    out.push_back(static_cast<std::uint8_t>(0x80 | ((tableBits - 1) << 4) | (tableBits - 1)));
    out.push_back(0); // background colour index
    out.push_back(0); // no aspect ratio
    for (std::size_t i = 0; i < (std::size_t{1} << tableBits); ++i) {
        const Rgb c = i < g.palette_.size() ? g.palette_[i] : Rgb{};
        out.push_back(c.r);
        out.push_back(c.g);
        out.push_back(c.b);
    }
    // NETSCAPE2.0 application extension: loop forever.
    const std::uint8_t loop[] = {0x21, 0xff, 0x0b, 'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0',
                                 0x03, 0x01, 0x00, 0x00, 0x00};
    out.insert(out.end(), loop, loop + sizeof loop);
    return g;
}

std::uint8_t GifEncoder::indexOf(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const std::uint32_t key = (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b;
    if (auto it = nearest_.find(key); it != nearest_.end()) return it->second;
    std::size_t best = 0;
    int bestDistance = 1 << 30;
    for (std::size_t i = 0; i < palette_.size(); ++i) {
        const int dr = int{palette_[i].r} - r, dg = int{palette_[i].g} - g, db = int{palette_[i].b} - b;
        const int d = dr * dr + dg * dg + db * db;
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
            if (d == 0) break;
        }
    }
    const auto index = static_cast<std::uint8_t>(best);
    nearest_.emplace(key, index);
    return index;
}

void GifEncoder::addFrame(const std::uint8_t* rgba, int pitch, int delayCentiseconds) {
    if (finished_) return;
    const auto w = static_cast<std::size_t>(width_);
    const auto h = static_cast<std::size_t>(height_);
    std::vector<std::uint8_t> indices(w * h);
    for (std::size_t y = 0; y < h; ++y) {
        const std::uint8_t* row = rgba + y * static_cast<std::size_t>(pitch);
        for (std::size_t x = 0; x < w; ++x)
            indices[y * w + x] = indexOf(row[4 * x], row[4 * x + 1], row[4 * x + 2]);
    }
    // The rectangle that differs from the previous frame (the whole picture for the first).
    std::size_t x0 = 0, y0 = 0, x1 = w, y1 = h;
    if (!previous_.empty()) {
        x0 = w;
        y0 = h;
        x1 = 0;
        y1 = 0;
        for (std::size_t y = 0; y < h; ++y)
            for (std::size_t x = 0; x < w; ++x)
                if (indices[y * w + x] != previous_[y * w + x]) {
                    if (x < x0) x0 = x;
                    if (y < y0) y0 = y;
                    if (x + 1 > x1) x1 = x + 1;
                    if (y + 1 > y1) y1 = y + 1;
                }
        if (x1 == 0) { // nothing changed: a 1×1 frame that repeats the top-left pixel
            x0 = y0 = 0;
            x1 = y1 = 1;
        }
    }
    std::vector<std::uint8_t> sub;
    sub.reserve((x1 - x0) * (y1 - y0));
    for (std::size_t y = y0; y < y1; ++y)
        sub.insert(sub.end(), indices.begin() + static_cast<std::ptrdiff_t>(y * w + x0),
                   indices.begin() + static_cast<std::ptrdiff_t>(y * w + x1));

    auto& out = bytes_;
    const int delay = delayCentiseconds < 0 ? 0 : (delayCentiseconds > 65535 ? 65535 : delayCentiseconds);
    // Graphic control extension: disposal 1 (leave the frame in place), no transparency.
    out.push_back(0x21);
    out.push_back(0xf9);
    out.push_back(0x04);
    out.push_back(0x04);
    put16(out, delay);
    out.push_back(0x00);
    out.push_back(0x00);
    // Image descriptor, no local colour table.
    out.push_back(0x2c);
    put16(out, static_cast<int>(x0));
    put16(out, static_cast<int>(y0));
    put16(out, static_cast<int>(x1 - x0));
    put16(out, static_cast<int>(y1 - y0));
    out.push_back(0x00);
    out.push_back(static_cast<std::uint8_t>(minCodeSize_));
    const std::vector<std::uint8_t> codes = lzwCompress(sub.data(), sub.size(), minCodeSize_);
    for (std::size_t i = 0; i < codes.size(); i += 255) {
        const std::size_t n = codes.size() - i < 255 ? codes.size() - i : 255;
        out.push_back(static_cast<std::uint8_t>(n));
        out.insert(out.end(), codes.begin() + static_cast<std::ptrdiff_t>(i),
                   codes.begin() + static_cast<std::ptrdiff_t>(i + n));
    }
    out.push_back(0x00); // block terminator
    previous_ = std::move(indices);
    ++frames_;
}

const std::vector<std::uint8_t>& GifEncoder::finish() {
    if (!finished_) {
        bytes_.push_back(0x3b);
        finished_ = true;
    }
    return bytes_;
}

Status GifEncoder::writeFile(const std::string& path) {
    const auto& bytes = finish();
    std::ofstream f(path, std::ios::binary);
    if (!f) return Error{path + ": cannot open for writing"};
    f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!f) return Error{path + ": write failed"};
    return {};
}

} // namespace umirope::render
