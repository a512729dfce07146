#pragma once
// Procedural meshes for the benchmarks, as indexed polygon lists ready for
// build_polygon_mesh(). The same specs name the same meshes (same V/E/F, same
// positions) as the comparison benchmarks of other mesh libraries, so that times
// on `cube:408` here and there are times on the same surface:
//
//   cube      the 6-quad cube, corners at +-1
//   cube:N    the cube with N x N quads on each side, welded at the seams:
//             V = 6N^2 + 2, E = 12N^2, F = 6N^2, genus 0 (cube:408 = 998,784 quads)
//   ico       the icosahedron on the unit sphere: 12/30/20
//   ico:L     the icosahedron split L times 1-to-4, new vertices pushed onto the
//             unit sphere: V = 10*4^L + 2, E = 30*4^L, F = 20*4^L
//
// Every face is counter-clockwise seen from outside.
#include <string>

#include "dlfl/builder.h"

namespace topmod::bench {

PolygonMeshInput cube_grid(int n);       // n in 1..8192
PolygonMeshInput icosphere(int levels);  // levels in 0..10

// Parses a spec above; InvalidInput naming the spec when it is not one.
PolygonMeshInput generate_mesh(const std::string& spec);

}  // namespace topmod::bench
