#pragma once
// Moving an end through the scenery: clipMotion cuts a motion into free legs, stopping on the
// faces of tiles (collide.hpp) and of moving boxes (boxes.hpp) and sliding along them.

#include "umirope/detail/boxes.hpp"
#include "umirope/detail/collide.hpp"

namespace umirope::detail {

// Moves from `from` toward `to`, stopping at solid faces (of tiles and of the boxes of the set)
// and sliding along them (the component
// of the motion into a face is dropped, the rest kept; at a diagonal face the target is
// projected onto the face's line). Every leg is free: a stop rounded onto its face is traced
// again, and when rounding would make the leg clip a corner the end stops at the last grid
// vertex it passed exactly through, or where it was. Two different diagonal faces in one
// motion (a V-shaped valley) block both axes: the end is wedged.
template <class T>
ClippedMotion<T> clipMotion(const TileMap& map, Vec2<T> from, Vec2<T> to, const BoxSet<T>& boxes = {}) {
    ClippedMotion<T> out;
    Vec2<T> p = from;
    Vec2<T> target = to;
    bool vertexSlid = false; // one slide out of a vertex a motion (then it stays)
    // Each pass adds a leg, or stops the end on a face (dropping a component of the target);
    // a start already inside the solid (a tile set under it) has neither, and the end stays.
    for (int pass = 0; pass < ClippedMotion<T>::kMaxLegs + 2 && out.legs < ClippedMotion<T>::kMaxLegs; ++pass) {
        if (p == target) break;
        const Entry<T> en = firstEntry(map, boxes, p, target);
        if (!en.hit) {
            out.legEnd[out.legs++] = target;
            break;
        }
        Vec2<T> stop = en.stop;
        if (!en.exactStop && firstEntry(map, boxes, p, stop).hit) {
            if (en.haveVertex && !(en.vertex == p)) {
                out.legEnd[out.legs++] = en.vertex; // go on from the vertex toward the same target
                p = en.vertex;
                continue;
            }
            out.blockedX = out.blockedY = true; // no free stop on the face: stay
            break;
        }
        if (en.faceDiag) {
            const Diagonal<T> d = diagonalOf<T>(shapeAt(map, en.cx, en.cy), en.cx, en.cy, map.tileSize());
            if (out.blockedDiag && (out.diagX != d.nx || out.diagY != d.ny)) out.blockedX = out.blockedY = true;
            out.blockedDiag = true;
            out.diagX = d.nx;
            out.diagY = d.ny;
            if (!(stop == p)) out.legEnd[out.legs++] = stop;
            p = stop;
            target = projectOntoDiagonal(target, d);
            continue;
        }
        if (!en.faceX && !en.faceY) break;
        if (!vertexSlid && en.exactStop && (stop == p || (en.faceX && en.faceY))) {
            // Stopped at a vertex (or where it stands): with a slope around, it may slide on a face.
            if (const VertexSlide<T> vs = vertexSlide(map, stop, target); vs.found) {
                vertexSlid = true;
                if (!(stop == p)) out.legEnd[out.legs++] = stop;
                p = stop;
                target = vs.target;
                if (vs.nx != 0) {
                    if (out.blockedDiag && (out.diagX != vs.nx || out.diagY != vs.ny))
                        out.blockedX = out.blockedY = true;
                    out.blockedDiag = true;
                    out.diagX = vs.nx;
                    out.diagY = vs.ny;
                } else {
                    out.blockedX = out.blockedX || vs.rx == 0;
                    out.blockedY = out.blockedY || vs.ry == 0;
                }
                continue;
            }
        }
        out.blockedX = out.blockedX || en.faceX;
        out.blockedY = out.blockedY || en.faceY;
        if (!(stop == p)) out.legEnd[out.legs++] = stop;
        p = stop;
        if (en.faceX) target.x = stop.x;
        if (en.faceY) target.y = stop.y;
    }
    return out;
}

} // namespace umirope::detail
