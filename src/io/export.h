#pragma once
// Export to other programs, and import of what they write (read_mesh and write_mesh
// choose these by extension; the functions here work on bytes in memory).
//
// Every format here holds triangles or plain polygons, so what a polygon list cannot
// say (point-spheres, 2-gons) is left out with a warning, as are boundary faces.
// Triangles are those the renderer draws (dlfl/geometry.h): the fan (p0, p_i, p_(i+1))
// of each convex face from its first corner (operators.md 0.8), ear clipping for a
// concave face, whose fan would reach outside it (a deviation from 0.8).
//
// - OBJ + MTL (io/obj_io.cpp, io/mtl_io.cpp; export_mesh below): the .mtl gives each mesh
//   material its Kd and its image, or WriteOptions::texture_image; per-corner `vt` (and `vn`
//   unless NormalsMode::none), `o`/`g` for the faces' object and group names.
// - glTF 2.0, .gltf (JSON, the buffer inline as a data URI, the image by its uri) and
//   .glb (one binary file, the image inside): one mesh, one primitive per material,
//   triangles; a glTF vertex per distinct (position, normal, texture coordinate), so
//   vertices are split exactly where per-corner data differ; unit normals as
//   WriteOptions::normals says (shading_normals, dlfl/geometry.h: split at creases, so a
//   cube stays faceted), none for NormalsMode::none; accessor min/max; V flipped (glTF's texture origin is the top
//   left). Written through tinygltf, which checks nothing: the writer does. Read back: triangles of every primitive of
//   the default scene (node transforms applied), vertices merged where their positions are equal, built like an OBJ.
// - STL, binary (default) or ASCII: the face triangles with their face's normal
//   (outward, as the mesh's faces are). Read back with vertices merged where their
//   positions are equal.
// - PLY, binary little-endian (default) or ASCII: vertices and polygon faces. Read:
//   ASCII and binary of either byte order, any scalar types, vertex x y z with optional
//   nx ny nz and texture coordinates (s t, u v or texture_u texture_v; per vertex, so
//   every corner of a vertex gets its vertex's), faces from the list vertex_indices (or
//   vertex_index); other elements and properties are skipped by their declared types.
// STL and PLY are Z-up (UpAxis in io/mesh_io.h): `up` says how positions and normals
// turn between the mesh's Y-up and the file.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/mesh_io.h"

namespace topmod {

// glTF. `binary` selects .glb. `base_dir` is where a relative texture_image is found
// (to embed it in a .glb; a .gltf only names it). Throws IoError.
std::string write_gltf_bytes(const Mesh& mesh, const WriteOptions& options, bool binary, const std::string& base_dir,
                             std::vector<std::string>* warnings = nullptr);
// Reads .gltf or .glb bytes (told apart by the "glTF" magic); `base_dir` resolves
// external buffers. Throws IoError naming `name`.
ReadResult read_gltf_bytes(std::string_view bytes, const std::string& name, const std::string& base_dir,
                           const ReadOptions& options = {});

// STL. ASCII starts "solid", binary has an 80-byte header and a triangle count.
std::string write_stl_bytes(const Mesh& mesh, bool ascii, std::vector<std::string>* warnings = nullptr,
                            UpAxis up = UpAxis::z);
struct StlTriangle {
  Vec3 normal;
  Vec3 p[3];
};
// The triangles as stored (either encoding; in the file's axes). Throws IoError "NAME:LINE: ..." (ASCII) or
// "NAME: ..." (binary).
std::vector<StlTriangle> read_stl_triangles(std::string_view bytes, const std::string& name);
ReadResult read_stl_bytes(std::string_view bytes, const std::string& name, const ReadOptions& options = {});

// PLY: vertex x y z (float), with `normals` also nx ny nz (float), face vertex_indices
// (uchar count, int indices). PLY has one normal per vertex and its readers rebuild the
// surface from shared vertex indices, so vertices are not split at creases: each gets the
// smooth normal of all its faces (shading_normals with no crease), whatever the mode.
std::string write_ply_bytes(const Mesh& mesh, bool ascii, std::vector<std::string>* warnings = nullptr,
                            UpAxis up = UpAxis::z, bool normals = false);
// Any PLY (see above). Throws IoError "NAME:LINE: ..." (header, ASCII data) or
// "NAME: ELEMENT N: ..." (binary data).
ReadResult read_ply_bytes(std::string_view bytes, const std::string& name, const ReadOptions& options = {});

// The .mtl text for a mesh's materials: each with its Kd and its own image (by bare file
// name), or, for one without an image, `texture_image` when that is set (io/mtl_io.cpp).
std::string write_mtl_text(const Mesh& mesh, const std::string& texture_image);

// One material of an MTL file: its name, Kd (0.8 grey when the file gives none) and
// map_Kd image as the file names it.
struct MtlMaterial {
  std::string name;
  Vec3 kd;
  bool has_kd = false;
  std::string map_kd;
};
// Reads `newmtl`, `Kd` and `map_Kd`; other statements are tolerated. Throws IoError
// "NAME:LINE: ..." for a Kd that is not a colour or a statement before any `newmtl`.
std::vector<MtlMaterial> read_mtl_text(std::string_view text, const std::string& name);

// The one export of the modeler and the CLI: write_mesh, and for OBJ its materials too.
// An OBJ of a mesh with materials (more than the default one, or any with a colour or
// image) gets `mtllib NAME.mtl` (NAME the .obj's stem), the
// .mtl beside it with every material's Kd and map_Kd, and each material's image copied
// beside the .obj under its bare file name. Every file is written atomically; an image
// that cannot be found or read is a warning, not a failure. A .gltf or .glb without
// WriteOptions::texture_image gives each material its own image as its base colour
// texture (a .gltf refers to it copied beside itself, a .glb embeds it) or, without one,
// its Kd as its base colour. Returns the warnings.
std::vector<std::string> export_mesh(const std::string& path, const Mesh& mesh, const WriteOptions& options = {});

namespace io_detail {

// A mesh position (or normal) in the axes of an STL or PLY file, and back. Zeros stay
// +0 (0.0 - 0.0), so that no -0 reaches a file.
inline Vec3 to_file_axes(const Vec3& p, UpAxis up) { return up == UpAxis::z ? Vec3(p.x, 0.0 - p.z, p.y) : p; }
inline Vec3 from_file_axes(const Vec3& p, UpAxis up) { return up == UpAxis::z ? Vec3(p.x, p.z, 0.0 - p.y) : p; }

// What the exporters write: live faces of three or more corners that are not boundary faces.
inline bool is_exported_face(const Mesh& m, FaceId f) { return m.degree(f) >= 3 && !m.is_boundary(f); }

}  // namespace io_detail

}  // namespace topmod
