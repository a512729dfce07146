#pragma once
// Extrusions (docs/operators.md section 2). Each acts on every selected face
// independently, in selection order, and never changes the genus (except the
// Scherk-Collins option, which adds one handle per hole).

// The building block is extrude-step(f, Q): a sheet S(Q) is created and its back
// face bridged to f, corner i of f (walking from f's first corner) to Q[i]; the
// sheet's front face becomes the new cap.

//        q3 ------ q2                   cap (q0 .. q(n-1))
//        /|       /|                    side quads (p_i, p_i+1, q_i+1, q_i)
//      q0 ------ q1|        per step:   V+n, E+2n, F+n
//       | p3 ----|-p2       (bridge-tri: E+3n, F+2n)
//       |/       |/
//      p0 ------ p1   (f)

// N and C are the face normal and centroid (operators.md 0.3) of the current cap at
// the start of each step; rotations are right-handed about N through C.

// Scale: a scale within 1e-9 of 0 or of 1 leaves the points alone (operators.md 2.1
// says so for the cubical extrusion; the Doo-Sabin and octahedral extrusions follow
// the same rule so that scale 0 never collapses a cap to a point).
#include <string>
#include <vector>

#include "dlfl/mesh.h"
#include "ops/registry.h"

namespace topmod {

struct ExtrudeResult {
  FaceId top_face;                 // the final cap (invalid for stellations, which have none)
  std::vector<FaceId> side_faces;  // every other new face, step by step
  std::vector<VertexId> vertices;  // the new vertices
  int handles = 0;                 // Scherk-Collins holes added
};

// Why face f cannot be extruded (dead, a point-sphere, fewer than 3 corners, no
// normal because it is degenerate), or empty when it can.
std::string why_not_extrude(const Mesh& m, FaceId f);
bool can_extrude(const Mesh& m, FaceId f);

// The Scherk-Collins holes of operators.md 2.9: after each step, pairs of the new side
// quads are joined through the tube by linear handles (operators.md 5.2) of
// `hole_segments` segments, corners matched by the closest pair.
struct ScherkCollinsParams {
  double pinch = 1.0;         // sigma at the pinch centre
  double pinch_center = 0.5;  // kappa
  double pinch_width = 1.0;   // beta, the exponent
  int hole_segments = 2;
  int init_skip = 1;   // first quad paired
  int skip = 0;        // quads skipped between pairs
  int hole_twist = 1;  // ring shift added per following band
};

struct CubicalExtrudeParams {
  double length = 2.0;  // d
  double rotation_degrees = 0.0;
  double scale = 1.0;           // s
  int segments = 1;             // k
  bool triangulate = false;     // bridge-tri: two triangles per side quad
  bool scherk_collins = false;  // needs an even face degree and no triangulation
  ScherkCollinsParams sc{};
};
std::vector<ExtrudeResult> extrude_cubical(Mesh& m, const std::vector<FaceId>& faces,
                                           const CubicalExtrudeParams& p = {});

struct DooSabinExtrudeParams {
  double length = 2.0;  // d
  double twist = 0.0;   // tau
  double scale = 1.0;   // s
  int segments = 1;     // k
};
// q_i = (1-tau) p_i + tau p_i+1 + d N, then the Doo-Sabin mask (Doo & Sabin 1978), then scale.
std::vector<ExtrudeResult> extrude_doo_sabin(Mesh& m, const std::vector<FaceId>& faces,
                                             const DooSabinExtrudeParams& p = {});

struct OctahedralExtrudeParams {
  double length = 2.0;
  double rotation_degrees = 0.0;
  double scale = 1.0;
  int segments = 1;
  bool mesh_flat_edges = false;  // delete the old face's edges afterwards (E-n, F-n per step)
};
// One new vertex over each edge midpoint; a band of triangles (p_i p_i+1 q_i), (q_i-1 p_i q_i):
// V+n, E+3n, F+2n per step.
std::vector<ExtrudeResult> extrude_octahedral(Mesh& m, const std::vector<FaceId>& faces,
                                              const OctahedralExtrudeParams& p = {});

struct StellateFaceParams {
  double length = 2.0;
};
//    p3 ---- p2        p3 ---- p2
//    |        |        | \   / |
//    |        |   ->   |  a    |     apex a = C + length N:  V+1, E+n, F+n-1
//    p0 ---- p1        p0 ---- p1
std::vector<ExtrudeResult> stellate_faces(Mesh& m, const std::vector<FaceId>& faces, const StellateFaceParams& p = {});
// Stellate at the centroid, stellate each of the n triangles at its centroid, lift the
// first apex by length N: 3n triangles, V+1+n, E+4n, F+3n-1.
std::vector<ExtrudeResult> double_stellate_faces(Mesh& m, const std::vector<FaceId>& faces,
                                                 const StellateFaceParams& p = {});

struct DodecahedralExtrudeParams {
  double angle_degrees = 40.0;  // theta
  double length1 = 0.5;
  double length2 = 1.0;
  double length3 = 1.0;  // (used squared, as in the original)
  int segments = 1;
  bool hexagonalize = false;  // k >= 2: merge consecutive rings of pentagons
};
// Per step: n lower pentagons (b_i b_i+1 r1_i+1 r2_i r1_i), n upper pentagons
// (r1_i+1 r2_i+1 r3_i+1 r3_i r2_i) and the cap (r3_0 .. r3_n-1): V+3n, E+5n, F+2n.
// With theta = asin(1/sqrt 5) and lengths 1 a regular pentagon grows into a regular dodecahedron.
std::vector<ExtrudeResult> extrude_dodecahedral(Mesh& m, const std::vector<FaceId>& faces,
                                                const DodecahedralExtrudeParams& p = {});

struct IcosahedralExtrudeParams {
  double angle_degrees = 50.0;  // theta
  double length1 = 0.5;
  double length2 = 0.7;
  double length3 = 0.8;
  int segments = 1;
};
// Per step: n triangles on the base edges, 5n triangles, the cap n-gon: V+3n, E+9n, F+6n.
// With theta = asin(sqrt 5 / 3) and lengths 1 a regular triangle grows into a regular icosahedron.
// Deviation: the top ring t_i is tilted about the edges m_i-s_i (see extrude.cpp), not
// about m_i-b_i as operators.md 2.7 writes, which would miss the icosahedron.
std::vector<ExtrudeResult> extrude_icosahedral(Mesh& m, const std::vector<FaceId>& faces,
                                               const IcosahedralExtrudeParams& p = {});

struct DomeExtrudeParams {
  double height = 1.0;  // h
  double twist = 0.0;   // tau
  double scale = 1.0;   // s
};
// Five Doo-Sabin steps then a low stellation: V+5n+1, E+11n, F+6n-1.
std::vector<ExtrudeResult> extrude_dome(Mesh& m, const std::vector<FaceId>& faces, const DomeExtrudeParams& p = {});

// Each options struct's parameters, declared once (names, ranges, labels, help; the defaults
// are the structs' own): the registry's parameters and the range check of every function
// above come from these.
const ParamSet<CubicalExtrudeParams>& cubical_extrude_params();
const ParamSet<DooSabinExtrudeParams>& doo_sabin_extrude_params();
const ParamSet<OctahedralExtrudeParams>& octahedral_extrude_params();
const ParamSet<StellateFaceParams>& stellate_face_params();
const ParamSet<DodecahedralExtrudeParams>& dodecahedral_extrude_params();
const ParamSet<IcosahedralExtrudeParams>& icosahedral_extrude_params();
const ParamSet<DomeExtrudeParams>& dome_extrude_params();

// Registers the operators above (category "Extrusion").
void register_extrusion_operators(Registry& reg);

}  // namespace topmod
