# Writes a C++ file that holds the bytes of IN as `const unsigned char NAME[]` and
# `const std::size_t NAME_size` in namespace umirope::render (cmake -DIN=... -DOUT=... -DNAME=...
# -P embed_file.cmake). The render library compiles levels/tiles.png in this way, so a picture
# never depends on where the program runs from.
file(READ "${IN}" hex HEX)
string(LENGTH "${hex}" digits)
math(EXPR size "${digits} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
string(REGEX REPLACE "(0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,)" "\\1\n  " bytes "${bytes}")
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by render/embed_file.cmake; do not edit.\n#include <cstddef>\nnamespace umirope::render {\nextern const unsigned char ${NAME}[];\nextern const std::size_t ${NAME}_size;\nconst unsigned char ${NAME}[] = {\n  ${bytes}\n};\nconst std::size_t ${NAME}_size = ${size};\n} // namespace umirope::render\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
