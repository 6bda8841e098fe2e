#!/usr/bin/env python3
"""Writes the Tiled twin (.tmj) of an ASCII level (.txt), and levels/shapes.png, the tileset of
the slope and belt tiles. The twin holds the same map and objects, so the test
ShippedLevels.TiledAndAsciiVersionsAreTheSameLevel keeps them equal.

  python3 tools/level_tmj.py levels/level4.txt [levels/level4.tmj]

Tilesets of the twin: "umirope" (levels/tiles.png: gid 1 rock, 2 weeds, 3-5 rock variants) and
"shapes" (levels/shapes.png, from gid 6): 6 slope_br '/', 7 slope_bl '\\', 8 slope_tr '7',
9 slope_tl 'r' (property `shape`), 10 belt right '>', 11 belt left '<' (property `conveyor`, the
`@belt` speed in force: one tile per speed and direction, from gid 12 for speeds other than 1).
Objects: 'S' start, 'G' goal (the bounding box), 'Y' stalks (4 segments of 3 px, stiffness
0.08 as level1's), 'P' platforms (each horizontal run, one tile tall, numbered in reading order)
with their `@path N x,y ... [speed S] [loop]` as a polyline object (offsets from the platform as
drawn) and the properties `path`, `speed`, `loop`. Standard library only.
"""
import json
import os
import struct
import sys
import zlib

SHAPES = {'/': 'slope_br', '\\': 'slope_bl', '7': 'slope_tr', 'r': 'slope_tl'}


def png(width, height, pixels):
    def chunk(kind, data):
        c = struct.pack('>I', len(data)) + kind + data
        return c + struct.pack('>I', zlib.crc32(kind + data) & 0xffffffff)
    raw = b''.join(b'\x00' + bytes(v for p in row for v in p) for row in pixels)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 6, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))


def shapes_png():
    """Six 8x8 tiles: the four slopes (stone, the diagonal lit), then two belts (stripes)."""
    stone, lit, clear = (70, 86, 120, 255), (168, 150, 120, 255), (0, 0, 0, 0)
    dark, stripe = (44, 44, 52, 255), (214, 196, 72, 255)
    rows = [[clear] * 48 for _ in range(8)]
    covers = [lambda u, v: u + v > 1, lambda u, v: v > u, lambda u, v: v < u, lambda u, v: u + v < 1]
    for t, cover in enumerate(covers):
        for y in range(8):
            for x in range(8):
                u, v = (x + 0.5) / 8, (y + 0.5) / 8
                if cover(u, v):
                    edge = not cover(u - 0.125, v - 0.125) or not cover(u + 0.125, v + 0.125) \
                        if t in (0, 3) else not cover(u + 0.125, v - 0.125) or not cover(u - 0.125, v + 0.125)
                    rows[y][t * 8 + x] = lit if edge else stone
    for t in (4, 5):
        for y in range(8):
            for x in range(8):
                rows[y][t * 8 + x] = (stripe if (x + (y if t == 4 else -y)) % 4 < 2 else dark) if y < 3 else stone
    return png(48, 8, rows)


def parse(path):
    rows, speeds, speed, paths = [], [], 1.0, {}
    for line in open(path).read().split('\n'):
        if line.startswith(';'):
            continue
        if line.startswith('@'):
            words = line[1:].split()
            if words and words[0] == 'belt':
                speed = float(words[1])
            if words and words[0] == 'path':
                points, pspeed, loop, i = [], 0.5, False, 2
                while i < len(words):
                    if words[i] == 'speed':
                        pspeed, i = float(words[i + 1]), i + 2
                        continue
                    if words[i] == 'loop':
                        loop = True
                    else:
                        x, y = words[i].split(',')
                        points.append((float(x) * 8, float(y) * 8))
                    i += 1
                paths[int(words[1])] = (points, pspeed, loop)
            continue
        rows.append(line)
        speeds.append(speed)
    while rows and not rows[-1].strip():
        rows.pop()
        speeds.pop()
    return rows, speeds, paths


def main():
    src = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.splitext(src)[0] + '.tmj'
    rows, speeds, paths = parse(src)
    w, h = max(len(r) for r in rows), len(rows)
    belt_tiles = {}  # (speed, +1/-1) -> tile id in "shapes"
    data, objects, goal, platforms = [], [], None, []
    for cy, row in enumerate(rows):
        for cx in range(w):
            c = row[cx] if cx < len(row) else '.'
            gid = 0
            if c == '#':
                gid = 1
            elif c == '~':
                gid = 2
            elif c in SHAPES:
                gid = 6 + '/\\7r'.index(c)
            elif c in '<>':
                key = (speeds[cy], 1 if c == '>' else -1)
                if key not in belt_tiles:
                    belt_tiles[key] = {(1.0, 1): 4, (1.0, -1): 5}.get(key, 6 + len(belt_tiles))
                gid = 6 + belt_tiles[key]
            elif c == 'S':
                objects.append({'type': 'start', 'name': 'start', 'x': cx * 8 + 4.0, 'y': cy * 8 + 8.0, 'point': True})
            elif c == 'G':
                x0, y0 = cx * 8, cy * 8
                goal = [x0, y0, x0 + 8, y0 + 8] if goal is None else \
                    [min(goal[0], x0), min(goal[1], y0), max(goal[2], x0 + 8), max(goal[3], y0 + 8)]
            elif c == 'Y':
                objects.append({'type': 'stalk', 'name': 'stalk', 'x': cx * 8 + 4.0, 'y': cy * 8 + 8.0, 'point': True,
                                'properties': [{'name': 'segments', 'type': 'int', 'value': 4},
                                               {'name': 'segmentLength', 'type': 'float', 'value': 3.0},
                                               {'name': 'stiffness', 'type': 'float', 'value': 0.08}]})
            elif c == 'P':
                if cx > 0 and row[cx - 1] == 'P':
                    platforms[-1][2] += 8
                else:
                    platforms.append([cx * 8.0, cy * 8.0, 8])
            elif c not in '. ':
                sys.exit('%s: %r is not written by this tool' % (src, c))
            data.append(gid)
    objects.append({'type': 'goal', 'name': 'goal', 'x': goal[0], 'y': goal[1], 'width': goal[2] - goal[0],
                    'height': goal[3] - goal[1]})
    for n, (px, py, pw) in enumerate(platforms):
        points, pspeed, loop = paths.get(n, ([(px, py)], 0.5, False))
        path_id = len(objects) + 2  # ids are given in order below: the path follows its platform
        objects.append({'type': 'platform', 'name': 'platform%d' % n, 'x': px, 'y': py, 'width': pw, 'height': 8,
                        'properties': [{'name': 'path', 'type': 'object', 'value': path_id},
                                       {'name': 'speed', 'type': 'float', 'value': pspeed},
                                       {'name': 'loop', 'type': 'bool', 'value': loop}]})
        objects.append({'type': 'path', 'name': 'path%d' % n, 'x': px, 'y': py,
                        'polyline': [{'x': x - px, 'y': y - py} for x, y in points]})
    for i, o in enumerate(objects):
        o.setdefault('width', 0)
        o.setdefault('height', 0)
        o.update({'id': i + 1, 'rotation': 0, 'visible': True})
    solid = [{'id': i, 'properties': [{'name': 'solid', 'type': 'bool', 'value': i != 1}]} for i in range(5)]
    shape_tiles = [{'id': i, 'properties': [{'name': 'shape', 'type': 'string', 'value': SHAPES['/\\7r'[i]]}]}
                   for i in range(4)]
    for (speed, sign), tid in sorted(belt_tiles.items(), key=lambda kv: kv[1]):
        shape_tiles.append({'id': tid, 'properties': [{'name': 'conveyor', 'type': 'float', 'value': sign * speed}]})
    tmj = {
        'compressionlevel': -1, 'type': 'map', 'version': '1.10', 'tiledversion': '1.10.2',
        'orientation': 'orthogonal', 'renderorder': 'right-down', 'infinite': False,
        'width': w, 'height': h, 'tilewidth': 8, 'tileheight': 8, 'nextlayerid': 3,
        'nextobjectid': len(objects) + 1,
        'layers': [
            {'id': 1, 'name': 'solid', 'type': 'tilelayer', 'width': w, 'height': h, 'x': 0, 'y': 0,
             'opacity': 1, 'visible': True, 'data': data},
            {'id': 2, 'name': 'objects', 'type': 'objectgroup', 'draworder': 'topdown', 'x': 0, 'y': 0,
             'opacity': 1, 'visible': True, 'objects': objects},
        ],
        'tilesets': [
            {'firstgid': 1, 'name': 'umirope', 'tilewidth': 8, 'tileheight': 8, 'tilecount': 5, 'columns': 5,
             'margin': 0, 'spacing': 0, 'image': 'tiles.png', 'imagewidth': 40, 'imageheight': 8, 'tiles': solid},
            {'firstgid': 6, 'name': 'shapes', 'tilewidth': 8, 'tileheight': 8,
             'tilecount': max(6, 1 + max([t['id'] for t in shape_tiles])), 'columns': 6, 'margin': 0, 'spacing': 0,
             'image': 'shapes.png', 'imagewidth': 48, 'imageheight': 8, 'tiles': shape_tiles},
        ],
    }
    text = json.dumps(tmj, indent=1)
    with open(out, 'w') as f:
        f.write(text + '\n')
    with open(os.path.join(os.path.dirname(out) or '.', 'shapes.png'), 'wb') as f:
        f.write(shapes_png())


if __name__ == '__main__':
    main()
