#include "render/texture_image.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

#include "dlfl/errors.h"

namespace topmod {

namespace {

bool read_bytes(const std::string& path, std::string* out) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out->append(buf, n);
  const bool ok = !std::ferror(f);
  std::fclose(f);
  return ok;
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string join(const std::string& folder, std::string name) {
  for (char& c : name)
    if (c == '\\') c = '/';  // libraries written on Windows
  if (name.empty() || name[0] == '/' || folder.empty()) return name;
  return folder + "/" + name;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The first whitespace-separated token of s, removed from s.
std::string_view take_token(std::string_view& s) {
  s = trim(s);
  size_t e = 0;
  while (e < s.size() && s[e] != ' ' && s[e] != '\t') ++e;
  std::string_view t = s.substr(0, e);
  s.remove_prefix(e);
  return t;
}

bool is_number(std::string_view t) {
  if (t.empty()) return false;
  char* end = nullptr;
  const std::string s(t);
  std::strtod(s.c_str(), &end);
  return end && *end == 0;
}

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower((unsigned char)a[i]) != std::tolower((unsigned char)b[i])) return false;
  return true;
}

// The file name of a map_Kd statement, after its options.
std::string map_file(std::string_view rest) {
  // Options and how many arguments they take; -o, -s and -t take one to three numbers.
  static const std::pair<const char*, int> fixed[] = {{"-blendu", 1}, {"-blendv", 1}, {"-bm", 1},      {"-boost", 1},
                                                      {"-cc", 1},     {"-clamp", 1},  {"-imfchan", 1}, {"-mm", 2},
                                                      {"-texres", 1}, {"-type", 1}};
  for (;;) {
    rest = trim(rest);
    if (rest.empty() || rest[0] != '-') break;
    std::string_view probe = rest;
    const std::string_view opt = take_token(probe);
    int args = -1;
    for (const auto& [name, n] : fixed)
      if (iequal(opt, name)) args = n;
    if (iequal(opt, "-o") || iequal(opt, "-s") || iequal(opt, "-t")) {
      rest = probe;
      for (int k = 0; k < 3; ++k) {
        std::string_view p2 = rest;
        if (!is_number(take_token(p2))) break;
        rest = p2;
      }
      continue;
    }
    if (args < 0) break;  // not an option we know: the file name starts with '-'
    rest = probe;
    for (int k = 0; k < args; ++k) take_token(rest);
  }
  return std::string(trim(rest));
}

}  // namespace

std::string find_diffuse_map(std::string_view text, const std::vector<std::string>& materials,
                             const std::string& folder) {
  std::vector<std::string> names, maps;  // material -> its map_Kd ("" when none)
  while (!text.empty()) {
    const size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    std::string_view rest = line;
    const std::string_view kw = take_token(rest);
    if (iequal(kw, "newmtl")) {
      names.emplace_back(trim(rest));
      maps.emplace_back();
    } else if (iequal(kw, "map_Kd") && !names.empty() && maps.back().empty()) {
      maps.back() = map_file(rest);
    }
  }
  if (materials.empty()) {
    for (const std::string& m : maps)
      if (!m.empty()) return join(folder, m);
    return "";
  }
  for (const std::string& want : materials)
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == want && !maps[i].empty()) return join(folder, maps[i]);
  return "";
}

namespace {

MeshTexture find_mesh_texture(const Mesh& mesh, const std::string& mesh_path, const std::string& mtllib) {
  MeshTexture t;
  const std::string checker = "; showing a checker pattern instead";
  if (mtllib.empty()) {
    t.message = "textured display: " + mesh_path + " names no material library (mtllib)" + checker;
    return t;
  }
  const std::string lib = join(folder_of(mesh_path), mtllib);
  std::string text;
  if (!read_bytes(lib, &text)) {
    t.message = "textured display: cannot read the material library " + lib + checker;
    return t;
  }
  // The materials the faces use, in order of first use; "default" (0) is nobody's name.
  std::vector<std::string> used;
  if (mesh.has_materials()) {
    std::vector<uint8_t> seen(mesh.material_names().size(), 0);
    for (FaceId f : mesh.faces()) {
      const uint32_t k = mesh.material(f);
      if (k == 0 || k >= seen.size() || seen[k]) continue;
      seen[k] = 1;
      used.push_back(mesh.material_names()[k]);
    }
  }
  t.image_path = find_diffuse_map(text, used, folder_of(lib));
  if (t.image_path.empty()) {
    t.message = "textured display: " + lib + " gives " + (used.empty() ? "no material" : "no material the faces use") +
                " an image (map_Kd)" + checker;
    return t;
  }
  try {
    t.image = std::make_shared<const RgbaImage>(read_image(t.image_path));
  } catch (const IoError& e) {
    t.message = std::string("textured display: ") + e.what() + checker;
    return t;
  }
  t.message = "textured display: " + t.image_path + " (" + std::to_string(t.image->width) + "x" +
              std::to_string(t.image->height) + ")";
  return t;
}

}  // namespace

MeshTexture load_mesh_texture(const Mesh& mesh, const std::string& mesh_path, const std::string& mtllib) {
  MeshTexture t = find_mesh_texture(mesh, mesh_path, mtllib);
  // Without texture coordinates there is nothing to sample with: say that first.
  if (!mesh.has_texcoords())
    t.message = "textured display: " + mesh_path + " has no texture coordinates, so it is shaded without a texture" +
                (t.image ? " (" + t.image_path + " is ready)" : std::string());
  return t;
}

}  // namespace topmod
