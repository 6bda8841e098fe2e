#pragma once
/// @file lines.hpp
/// Reading a text line by line, for every text reader (maps, paths, levels, replays, scripts), so
/// that they agree on line numbers, on '\r\n' files and on a final newline.

#include <optional>
#include <string_view>

namespace umirope {

/// One line of a text.
struct TextLine {
    std::string_view text; ///< the line without its '\n' and without a '\r' just before it
    int number = 0;        ///< 1 for the first line (for messages: "file:3: ...")
    bool last = false;     ///< nothing follows; a text that ends with '\n' ends with an empty last line
};

/// The lines of a text in order: `LineReader lines(text); while (auto line = lines.next()) ...`.
/// The text must outlive the reader and the lines.
class LineReader {
public:
    explicit LineReader(std::string_view text) : text_(text) {}

    /// The next line, or nothing after the last one.
    std::optional<TextLine> next() {
        if (done_) return std::nullopt;
        std::size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) end = text_.size();
        TextLine line{text_.substr(pos_, end - pos_), ++number_, end == text_.size()};
        if (!line.text.empty() && line.text.back() == '\r') line.text.remove_suffix(1);
        done_ = line.last;
        pos_ = end + 1;
        return line;
    }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    int number_ = 0;
    bool done_ = false;
};

} // namespace umirope
