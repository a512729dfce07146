#pragma once
// create-torus (docs/operators.md 5.1): a ring of S cross-sections, each a sheet, bridged
// in sequence, the last back to the first, with optional full and partial twists, a
// triangulated surface, or Scherk-Collins holes across every band (2.9).
//
//     sheet 0   sheet 1        sheet S-1              one band of m quads between
//      (o)  ->  (o)  -> .. ->  (o)  -> back to sheet 0   consecutive sections
//
// V = Sm, E = 2Sm (3Sm triangulated), F = Sm quads (2Sm triangles), genus 1; each
// Scherk-Collins hole adds one to the genus. Faces point outward.
#include "dlfl/mesh.h"
#include "highgenus/handles.h"

namespace topmod {

struct CreateTorusParams {
  int segments = 8;               // S
  double radius = 4.0;            // R of the core circle
  int section_vertices = 8;       // m
  double section_radius = 2.0;    // r
  double rotation_degrees = 0.0;  // rho (the original halves it; we do not)
  int twists = 0;                 // T
  int partial_twists = 0;         // k, also at most m - 1
  bool triangulate = false;       // exclusive with scherk_collins
  bool scherk_collins = false;    // needs an even m
  ScherkCollinsBandParams scherk{};
};

struct CreateTorusResult {
  Mesh mesh;
  std::vector<std::vector<FaceId>> bands;  // the faces of band i (between sections i and i+1)
  int scherk_collins_holes = 0;
};

// Throws InvalidInput naming the parameter and its range.
CreateTorusResult create_torus(const CreateTorusParams& params = {});

// The parameters of create-torus, declared once (the defaults are the struct's).
const ParamSet<CreateTorusParams>& create_torus_params();

}  // namespace topmod
