#!/usr/bin/env python3
"""Draws levels/tiles.png, the tileset of the shipped levels: 8 x 8 px tiles in one row.

  python3 tools/make_tiles.py [OUT]      (default: levels/tiles.png next to this script's tree)

Tile ids (Tiled's gid = id + 1):
  0 rock, inside          solid; the tile the levels place
  1 weeds                 decoration, not solid (ASCII '~')
  2 rock, open above      solid; a grassy top
  3 rock, open below      solid; a shadowed underside
  4 rock, open both       solid; a thin ledge
The renderer (render/game/game_view.cpp) picks 0, 2, 3 or 4 for each solid cell from its
neighbours above and below, so a map only ever places tile 0 (and 1). Standard library only.
"""
import os
import struct
import sys
import zlib

PALETTE = {
    '.': (0, 0, 0, 0),          # transparent
    'D': (40, 50, 78, 255),     # mortar, dark
    'M': (70, 86, 120, 255),    # stone
    'L': (98, 116, 156, 255),   # stone, lit edge
    'S': (28, 34, 54, 255),     # underside shadow
    'G': (150, 214, 110, 255),  # grass, light
    'g': (86, 170, 80, 255),    # grass
    'w': (46, 104, 62, 255),    # weeds, dark
    'W': (70, 140, 76, 255),    # weeds
}

ROCK_TOP = ["LLLLLLLD",
            "LMMMMMMD",
            "LMMMMMMD",
            "DDDDDDDD"]
ROCK_LOW = ["LLLDLLLL",
            "MMMDLMMM",
            "MMMDLMMM",
            "DDDDDDDD"]
GRASS = ["GGgGGGgG",
         "gGgggGgg",
         "gMgMggMg",
         "DDDDDDDD"]
UNDER = ["LLLDLLLL",
         "MMMDLMMM",
         "DMMDDMMD",
         "SSSSSSSS"]
WEEDS = ["........",
         "......W.",
         ".W....w.",
         ".w..W.w.",
         "..w.w.w.",
         "..w.wW..",
         ".Ww..w..",
         ".w..ww.."]

TILES = [
    ROCK_TOP + ROCK_LOW,  # 0 rock
    WEEDS,                # 1 weeds
    GRASS + ROCK_LOW,     # 2 open above
    ROCK_TOP + UNDER,     # 3 open below
    GRASS + UNDER,        # 4 open both
]


def png(width, height, rows):
    def chunk(kind, data):
        body = kind + data
        return struct.pack('>I', len(data)) + body + struct.pack('>I', zlib.crc32(body) & 0xffffffff)
    raw = b''.join(b'\x00' + bytes(row) for row in rows)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 6, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, '..', 'levels', 'tiles.png')
    for t in TILES:
        assert len(t) == 8 and all(len(r) == 8 for r in t), t
    rows = []
    for y in range(8):
        row = []
        for t in TILES:
            for ch in t[y]:
                row.extend(PALETTE[ch])
        rows.append(row)
    with open(out, 'wb') as f:
        f.write(png(8 * len(TILES), 8, rows))
    print('wrote %s (%dx8, %d tiles)' % (out, 8 * len(TILES), len(TILES)))


if __name__ == '__main__':
    main()
