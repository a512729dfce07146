// Wavefront MTL: the material library an OBJ names with `mtllib`. Read: `newmtl`, `Kd`
// and `map_Kd` (its options, such as "-s 1 1 1", are skipped: the last word is the
// image); every other statement (Ka, Ks, Ns, illum, other maps, ...) is tolerated and
// left out. Written: one material per mesh material, with its Kd and, when it has one,
// its image by bare file name (the image is copied beside the .mtl by export_mesh).
#include <cmath>
#include <cstring>

#include "io/export.h"
#include "io/text_scan.h"
#include "io/write_common.h"

namespace topmod {

using namespace io_detail;

namespace {

// How many words each `map_*` option takes after it (the MTL spec's list).
int map_option_arguments(std::string_view option) {
  if (option == "-blendu" || option == "-blendv" || option == "-cc" || option == "-clamp" || option == "-imfchan" ||
      option == "-bm" || option == "-boost" || option == "-texres")
    return 1;
  if (option == "-mm") return 2;
  if (option == "-o" || option == "-s" || option == "-t") return 3;
  return -1;
}

std::string bare_file_name(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::vector<MtlMaterial> read_mtl_text(std::string_view text0, const std::string& name) {
  const std::string_view text = checked_text(text0, name, "MTL");
  std::vector<MtlMaterial> out;
  uint64_t ln = 0;
  size_t at = 0;
  while (at <= text.size()) {
    size_t eol = text.find('\n', at);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(at, eol - at);
    at = eol + 1;
    ++ln;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    Scanner s(line);
    s.skip_blanks();
    if (s.at_end() || *s.p == '#') continue;
    const std::string_view kw = s.word();
    if (kw == "newmtl") {
      const std::string_view material = s.rest_trimmed();
      if (material.empty()) fail(name, ln, "'newmtl' without a material name");
      out.push_back({std::string(material), {0.8, 0.8, 0.8}, false, ""});
      continue;
    }
    if (kw != "Kd" && kw != "map_Kd") continue;  // other statements: tolerated
    if (out.empty()) fail(name, ln, quote(kw) + " before any 'newmtl': it belongs to no material");
    MtlMaterial& m = out.back();
    if (kw == "Kd") {
      s.skip_blanks();
      if (!s.at_end() && (*s.p == 's' || *s.p == 'x'))  // "Kd spectral ..." / "Kd xyz ...": not RGB
        fail(name, ln, "'Kd' with a spectral or CIE XYZ colour: only 'Kd R G B' is read");
      double rgb[3];
      int n = 0;
      for (; n < 3; ++n) {
        s.skip_blanks();
        if (s.at_end_or_comment()) break;
        const char* start = s.p;
        if (!s.number(rgb[n]) || !s.at_boundary() || !std::isfinite(rgb[n])) {
          s.p = start;
          fail(name, ln, "'Kd': " + quote(s.token_here()) + " is not a number");
        }
      }
      if (n == 0) fail(name, ln, "'Kd' needs a colour: 'Kd R G B'");
      if (n == 1) rgb[1] = rgb[2] = rgb[0];  // one number: a grey (as the MTL spec allows)
      if (n == 2) fail(name, ln, "'Kd' needs 3 numbers (R G B), found 2");
      m.kd = {rgb[0], rgb[1], rgb[2]};
      m.has_kd = true;
    } else {
      // map_Kd [-option args...] FILE: the file is what follows the options (it may hold blanks).
      while (true) {
        s.skip_blanks();
        if (s.at_end() || *s.p != '-') break;
        const char* start = s.p;
        const std::string_view option = s.word();
        const int args = map_option_arguments(option);
        if (args < 0) {
          s.p = start;
          break;  // a file name that starts with '-'
        }
        for (int i = 0; i < args; ++i) {
          s.skip_blanks();
          // -s, -o and -t take 1 to 3 numbers: stop at the first word that is not one.
          const char* w = s.p;
          double x = 0;
          if (args == 3 && i > 0 && !(s.number(x) && s.at_boundary())) {
            s.p = w;
            break;
          }
          s.p = w;
          s.word();
        }
      }
      const std::string_view file = s.rest_trimmed();
      if (file.empty()) fail(name, ln, "'map_Kd' without an image file name");
      m.map_kd = std::string(file);
    }
  }
  return out;
}

std::string write_mtl_text(const Mesh& mesh, const std::string& texture_image) {
  std::string out = "# materials written by TopMod\n";
  const std::vector<std::string>& names = mesh.material_names();
  for (uint32_t i = 0; i < names.size(); ++i) {
    const Mesh::MaterialLook& look = mesh.material_look(i);
    // A material's own image first; the export's one image (WriteOptions::texture_image)
    // colours the materials that have none, in plain white so that it shows as it is.
    const std::string image = !look.map_kd.empty() ? bare_file_name(look.map_kd) : texture_image;
    const Vec3 kd = image.empty() || !look.map_kd.empty() ? look.kd : Vec3(1, 1, 1);
    char buf[3 * 32 + 8], *c = buf;
    c = format_double(c, kd.x);
    *c++ = ' ';
    c = format_double(c, kd.y);
    *c++ = ' ';
    c = format_double(c, kd.z);
    out += "\nnewmtl " + names[i] + "\n";
    out += "Ka 0 0 0\nKd " + std::string(buf, c) + "\nKs 0 0 0\nNs 1\nd 1\nillum 1\n";
    if (!image.empty()) out += "map_Kd " + image + "\n";
  }
  return out;
}

}  // namespace topmod
