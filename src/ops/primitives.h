#pragma once
// Primitives: the meshes a session starts from. Each is built from exact index lists
// through build_polygon_mesh (the point-sphere through create_vertex), so the builder
// checks it, and every face is counter-clockwise seen from outside (outward normals).
//
// Sizes follow the original's sample meshes where they have one: the cube has its
// corners at +-1 with the vertex and face order of the original's cube.obj; the
// tetrahedron and dodecahedron are inscribed in that cube; the octahedron, the spherical
// cube, the geodesic dome and the buckminsterfullerene lie on the unit sphere.
//
// Every make_* throws InvalidInput, naming the parameter and its range, for a value
// outside the ranges declared by its params struct's ParamSet (below).
#include "dlfl/mesh.h"
#include "ops/registry.h"

namespace topmod {

// A lone vertex: one vertex, one one-corner face, no edge (V/E/F = 1/0/1).
Mesh make_point_sphere(const Vec3& position = {});
// (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1): 4/6/4.
Mesh make_tetrahedron();
// Corners at +-1, faces in the order of the original's cube.obj (faces 0 and 1 share an edge): 8/12/6.
Mesh make_cube();
// Vertices at +-1 on the axes: 6/12/8.
Mesh make_octahedron();
// The cube's corners plus (0, +-1/phi, +-phi) and its cyclic permutations: 20/30/12.
Mesh make_dodecahedron();
// (0, +-1, +-phi) and its cyclic permutations (edge length 2): 12/30/20.
Mesh make_icosahedron();
// Truncated icosahedron: the icosahedron's edges cut at their thirds: 60/90/32
// (12 pentagons, 20 hexagons).
Mesh make_soccer_ball();

struct SphericalCubeParams {
  int n = 4;  // quads along each side of a cube face
};
// The cube with n x n quads a side projected on the unit sphere (equal-angle spacing):
// V = 6n^2 + 2, E = 12n^2, F = 6n^2 (n = 4: 98/192/96).
Mesh make_spherical_cube(const SphericalCubeParams& params = {});

struct GeodesicParams {
  // Goldberg-Coxeter class (h, k) on the icosahedron; h + k >= 1.
  // T = h^2 + hk + k^2 triangles replace each of the icosahedron's faces.
  int h = 3, k = 3;
};
// Geodesic dome: V = 10T + 2, E = 30T, F = 20T triangles, on the unit sphere
// ((3,3): 272/810/540). Any class (h, k) works.
Mesh make_geodesic_dome(const GeodesicParams& params = {});
// The dome's dual, its vertices at the projected face centroids: V = 20T, E = 30T,
// F = 10T + 2 (12 pentagons, 10T - 10 hexagons; (3,3): 540/810/272).
Mesh make_buckminsterfullerene(const GeodesicParams& params = {});

// The plain torus of docs/operators.md section 5.1 (create-torus without the
// Scherk-Collins option).
struct TorusParams {
  int segments = 8;               // S
  double radius = 4.0;            // R of the core circle
  int section_vertices = 8;       // m
  double section_radius = 2.0;    // r
  double rotation_degrees = 0.0;  // rho, the cross-section's rotation
  int twists = 0;                 // T full twists
  int partial_twists = 0;         // k steps of 1/m turn, at most m-1
  bool triangulate = false;       // split every quad into two triangles
};
// V = Sm, E = 2Sm (3Sm triangulated), F = Sm quads (2Sm triangles), genus 1.
Mesh make_torus(const TorusParams& params = {});

// Each params struct's parameters, declared once (ops/params.h): the registry's parameters
// and the range check of every make_* above come from these.
const ParamSet<SphericalCubeParams>& spherical_cube_params();
const ParamSet<GeodesicParams>& geodesic_params();
const ParamSet<TorusParams>& torus_params();

// The primitives as registry entries (category "Primitives", creates_mesh = true).
void register_primitive_operators(Registry& reg);

}  // namespace topmod
