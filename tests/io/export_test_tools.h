#pragma once
// Helpers of the export tests: meshes to export, and the outside readers (assimp, the
// Khronos glTF validator through node, Blender when installed) run as programs.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "dlfl/builder.h"
#include "dlfl/mesh.h"
#include "io_test_util.h"

namespace topmod::testing {

struct CommandResult {
  int status = -1;     // exit status (-1: could not run)
  std::string output;  // stdout and stderr together
};
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
// Blender, a required test client (scripts/setup.sh installs Debian's), run headless on
// `script` with `args` after "--". Debian's Blender runs the system Python 3.11: it gets a
// clean environment with PATH=/usr/bin:/bin (no pyenv Python, no PYENV_* variables) and a
// HOME of its own, or it loads the wrong standard library. Status -1 when `blender` (the
// path CMake found) is missing.
inline CommandResult run_blender(const std::string& blender, const std::string& script, const std::string& args,
                                 const std::string& home) {
  if (blender.empty() || blender.find("NOTFOUND") != std::string::npos)
    return {-1, "blender is not installed (scripts/setup.sh installs it)"};
  return run_command("env -i PATH=/usr/bin:/bin HOME=" + shell_quote(home) + " " + shell_quote(blender) +
                     " -b --factory-startup --python " + shell_quote(script) + " -- " + args);
}

// The number after "KEY:" in assimp info's summary (-1 when absent).
inline long assimp_count(const std::string& output, const std::string& key) {
  const size_t at = output.find("\n" + key + ":");
  if (at == std::string::npos) return -1;
  return std::strtol(output.c_str() + at + key.size() + 2, nullptr, 10);
}
// Runs `assimp info FILE`; a test failure (not a skip) when assimp is missing, since
// scripts/setup.sh installs it.
// raw: without assimp's post-processing (which triangulates, and merges materials that
// look the same).
inline CommandResult assimp_info(const std::string& file, bool raw = false) {
  const std::string assimp = TOPMOD_ASSIMP;
  EXPECT_FALSE(assimp.empty() || assimp.find("NOTFOUND") != std::string::npos)
      << "assimp (Debian assimp-utils) is not installed: run scripts/setup.sh";
  return run_command(shell_quote(assimp) + " info " + shell_quote(file) + (raw ? " -r" : ""));
}

// Runs tests/io/validate_gltf.js on the files; fails (not skips) without node or the
// validator, which scripts/setup.sh installs.
inline CommandResult validate_gltf(const std::vector<std::string>& files) {
  const std::string node = TOPMOD_NODE;
  EXPECT_FALSE(node.empty() || node.find("NOTFOUND") != std::string::npos)
      << "node is not installed: run scripts/setup.sh";
  std::string cmd = shell_quote(node) + " " + shell_quote(TOPMOD_GLTF_VALIDATE_JS);
  for (const auto& f : files) cmd += " " + shell_quote(f);
  return run_command(cmd);
}

// A 2 x 2 RGB PNG (red, green / blue, white), for textures.
inline const std::vector<unsigned char>& tiny_png() {
  static const std::vector<unsigned char> png{
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00,
      0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00, 0x00, 0xfd, 0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00, 0x12, 0x49,
      0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xc0, 0x00, 0xc2, 0x0c, 0xff, 0x81, 0x00, 0x00, 0x1f, 0xee,
      0x05, 0xfb, 0x0b, 0xd9, 0x68, 0x8b, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  return png;
}
inline void write_tiny_png(const std::string& path) {
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(tiny_png().data()), tiny_png().size()));
}

// The cube with per-corner texture coordinates: corner j of face i at
// ((i + 1/8 + 3/4 ou_j) / 6, (1/8 + 3/4 ov_j) / 2), (ou, ov) running round the unit
// square: each face has its own inset square, so no two corners share a coordinate,
// and v < 1/2 is never its own flip 1 - v.
inline Mesh textured_cube() {
  PolygonMeshInput in;
  in.positions = {{1, 1, 1}, {1, 1, -1}, {-1, 1, -1}, {-1, 1, 1}, {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}, {-1, -1, 1}};
  const uint32_t faces[6][4] = {{0, 1, 2, 3}, {4, 5, 1, 0}, {5, 6, 2, 1}, {6, 7, 3, 2}, {7, 4, 0, 3}, {7, 6, 5, 4}};
  const double sq[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 6; ++i) {
    in.add_face({faces[i][0], faces[i][1], faces[i][2], faces[i][3]});
    for (int j = 0; j < 4; ++j)
      in.texcoords.push_back({(i + 0.125 + 0.75 * sq[j][0]) / 6.0, (0.125 + 0.75 * sq[j][1]) / 2.0});
  }
  return build_polygon_mesh(in);
}

// The cube with its top and bottom faces in material "red", the rest in "default".
inline Mesh two_material_cube() {
  Mesh m = cube_mesh();
  const uint32_t red = m.add_material("red");
  m.set_material(face_by_rank(m, 0), red);
  m.set_material(face_by_rank(m, 5), red);
  return m;
}

// Triangles a fan triangulation gives: sum over written faces of (degree - 2).
inline long fan_triangles(const Mesh& m) {
  long t = 0;
  for (FaceId f : m.faces())
    if (!m.is_boundary(f) && m.degree(f) >= 3) t += long(m.degree(f)) - 2;
  return t;
}

}  // namespace topmod::testing
