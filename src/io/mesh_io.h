#pragma once
// Reading and writing meshes, by file extension: .obj, .off, .dlfl (and the export
// formats added by later layers). Every reader builds through the core's validating
// builder and refuses a bad file with an IoError whose message starts "FILE:LINE: "
// (or "FILE: " when no line applies); no partial mesh is ever returned. Every writer
// writes a temporary file in the target's folder and renames it over the target.
//
// OBJ and OFF are polygon lists: a reader pairs each directed edge u->v with its
// v->u. Open meshes get a boundary face per hole (left out again by the writers, so
// an open mesh round-trips unchanged); inconsistently wound faces are turned round;
// unused vertices are dropped. What a polygon list cannot express (point-spheres,
// 2-gons, self-loops, multi-edges) makes the writers warn, naming .dlfl, which keeps
// the rotation system exactly (its layout and our additions: io/dlfl_io.cpp).
// Writers number live elements by rank (storage order) and never change the mesh;
// numbers are written in their shortest exact form, independent of the locale.
#include <string>
#include <string_view>
#include <vector>

#include "dlfl/errors.h"
#include "dlfl/mesh.h"

namespace topmod {

// Which axis points up in an STL or PLY file. TopMod is Y-up; STL is Z-up by convention
// (slicers and Blender lay a Y-up file on its side), so by default those two formats are
// written (x, y, z) -> (x, -z, y) and read back with the inverse (x, y, z) -> (x, z, -y).
// glTF is Y-up by definition and OBJ, OFF and .dlfl keep the coordinates as they are.
enum class UpAxis { y, z };

struct ReadOptions {
  // > 0: merge every vertex into the first earlier one closer than this before building
  // (OBJ, OFF, PLY; STL and glTF always merge equal positions); corners made equal to
  // their neighbour go, and faces left with fewer than three corners are dropped. A
  // merged vertex whose faces would touch only at it is split back, one per fan.
  double weld_epsilon = 0;
  bool reorient = true;          // turn inconsistently wound faces to agree with the first face
  bool close_boundaries = true;  // close each boundary loop with a face marked as a boundary face
  UpAxis up = UpAxis::z;         // STL and PLY: the file's up axis (see UpAxis)
};

struct ReadResult {
  Mesh mesh;
  std::vector<std::string> warnings;  // one line each: dropped vertices, reoriented faces, closed holes, ...
  // What the reader repaired, as numbers (the warnings say the same in words).
  size_t reoriented_faces = 0;  // faces turned round to agree with the first face of their component
  size_t boundary_faces = 0;    // boundary loops closed by a boundary face
  size_t dropped_vertices = 0;  // vertices no face uses
  size_t welded_vertices = 0;   // vertices merged into an earlier one by ReadOptions::weld_epsilon
  size_t dropped_faces = 0;     // faces that welding left with fewer than three corners
  std::string mtllib;           // the material library the file names (OBJ `mtllib`, .dlfl `mtllib`), if any
};

// What normals a writer gives OBJ, glTF and PLY. They are always computed from the mesh
// as written (dlfl/geometry.h, shading_normals), never taken from its stored per-corner
// normals, which edits do not keep up to date.
enum class NormalsMode {
  none,    // no normals (glTF requires none; its readers then make their own, flat)
  flat,    // every corner its face's normal
  smooth,  // every corner the angle-weighted normal of all faces at its vertex
  crease,  // smooth across edges whose dihedral angle is below crease_angle, split above
};

struct WriteOptions {
  NormalsMode normals = NormalsMode::crease;
  double crease_angle = 30;  // degrees, for NormalsMode::crease
  bool texcoords = true;     // write per-corner texture coordinates when the mesh has them (OBJ)
  std::string mtllib;        // written as the `mtllib` line (OBJ, .dlfl) when not empty; no .mtl file is written
  // The image the texture coordinates refer to, as a path relative to the output's
  // folder (or absolute). When set: OBJ also writes a .mtl beside the .obj (named by
  // `mtllib`, else after the .obj) with a material per mesh material, each with
  // `map_Kd` this image, and the .obj gets `mtllib` and a `usemtl` for every face group;
  // .gltf refers to the image by uri, .glb embeds it (io/export.h).
  std::string texture_image;
  // glTF without texture_image: per material index, the image its texture is (a path as
  // texture_image is; empty: none, the material's Kd is its base colour). export_mesh
  // fills it from the materials' looks, copying the images beside a .gltf.
  std::vector<std::string> material_images;
  bool ascii = false;     // STL and PLY: ASCII instead of binary
  UpAxis up = UpAxis::z;  // STL and PLY: the file's up axis (see UpAxis)
};

// Reads "none", "flat", "smooth" or "crease=DEG" (0 <= DEG <= 180) into `options`; false
// (options untouched) for anything else.
bool parse_normals_option(std::string_view text, WriteOptions& options);

// The extension of the file name in `path` ("x/a.OBJ" -> ".obj"; "" when it has none),
// lower-cased, as the readers and writers below choose by it.
std::string lower_extension(const std::string& path);

// Reads by extension (.obj, .off, .dlfl, and .gltf, .glb, .stl, .ply: io/export.h;
// case-insensitive). Throws IoError.
ReadResult read_mesh(const std::string& path, const ReadOptions& options = {});
// Writes by extension (.obj, .off, .dlfl, and .gltf, .glb, .stl, .ply: io/export.h);
// returns warnings (e.g. what OBJ cannot carry exactly). Throws IoError.
std::vector<std::string> write_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& options = {});

// The same, on text in memory; `name` stands in for the file name in messages.
ReadResult read_obj_text(std::string_view text, const std::string& name, const ReadOptions& options = {});
ReadResult read_off_text(std::string_view text, const std::string& name, const ReadOptions& options = {});
ReadResult read_dlfl_text(std::string_view text, const std::string& name);
std::string write_obj_text(const Mesh& mesh, const WriteOptions& options = {},
                           std::vector<std::string>* warnings = nullptr, const std::string& mtllib = "");
std::string write_off_text(const Mesh& mesh, std::vector<std::string>* warnings = nullptr);
std::string write_dlfl_text(const Mesh& mesh, const std::string& mtllib = "");

// Writes `contents` to a temporary file beside `path`, then renames it over `path`.
void write_file_atomically(const std::string& path, std::string_view contents);
// Reads a whole file; IoError naming the file when it cannot.
std::string read_file(const std::string& path);

}  // namespace topmod
