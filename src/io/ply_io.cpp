// PLY (Turk 1994): vertices (float x y z) and polygon faces, binary little-endian or
// ASCII. Texture coordinates and normals are not written (PLY has no standard
// per-corner layout for them; OBJ and glTF carry them).
#include <cstring>

#include "io/export.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

using namespace io_detail;

std::string write_ply_bytes(const Mesh& mesh, bool ascii, std::vector<std::string>* warnings) {
  if (warnings) add_exactness_warnings(mesh, "PLY", *warnings);
  const VertexNumbers vnum(mesh);
  size_t faces = 0;
  uint32_t max_degree = 0;
  for (FaceId f : mesh.faces())
    if (is_exported_face(mesh, f)) {
      ++faces;
      max_degree = std::max(max_degree, mesh.degree(f));
    }
  // The count type of the index list: uchar is what most readers expect; wider only
  // when a face needs it.
  const bool wide = max_degree > 255;
  OutBuffer out(mesh.num_vertices() * (ascii ? 40 : 12) + mesh.num_corners() * (ascii ? 8 : 4) + 512);
  out.append("ply\n");
  out.append(ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n");
  out.append("comment written by TopMod\n");
  out.append("element vertex ");
  out.put_uint(mesh.num_vertices());
  out.append("\nproperty float x\nproperty float y\nproperty float z\nelement face ");
  out.put_uint(faces);
  out.append(wide ? "\nproperty list uint int vertex_indices\nend_header\n"
                  : "\nproperty list uchar int vertex_indices\nend_header\n");
  auto put_bytes = [&](const void* p, size_t n) {
    char* c = out.room(n);
    std::memcpy(c, p, n);
    out.commit(c + n);
  };
  for (VertexId v : mesh.vertices()) {
    const Vec3& p = mesh.position(v);
    for (int k = 0; k < 3; ++k) {
      const float f = float(p[k]);
      if (ascii) {
        if (k) out.put_char(' ');
        out.put_double(double(f));  // the float's exact value, shortest
      } else {
        put_bytes(&f, 4);
      }
    }
    if (ascii) out.put_char('\n');
  }
  for (FaceId f : mesh.faces()) {
    if (!is_exported_face(mesh, f)) continue;
    const uint32_t d = mesh.degree(f);
    if (ascii) {
      out.put_uint(d);
    } else if (wide) {
      put_bytes(&d, 4);
    } else {
      const uint8_t d8 = uint8_t(d);
      put_bytes(&d8, 1);
    }
    for (CornerId c : mesh.face_corners(f)) {
      const int32_t i = int32_t(vnum[mesh.vertex(c)]);
      if (ascii) {
        out.put_char(' ');
        out.put_uint(uint64_t(i));
      } else {
        put_bytes(&i, 4);
      }
    }
    if (ascii) out.put_char('\n');
  }
  return out.take();
}

}  // namespace topmod
