// topmod-cli: the operators of the registry, headless and scriptable.
//
//   topmod-cli [INPUT | --primitive NAME[:k=v,...]] [--weld EPS] [--op NAME[:k=v,...]]...
//              [-o OUTPUT] [--stats] [--time] [--list-ops [--json]]
//
// Exit status: 0 done; 1 an operator refused its input (the mesh is left as it was
// before that operator, nothing is written); 2 a bad file or bad usage. Errors go to
// stderr as one line starting "topmod-cli: error: ". docs/cli.md has the details.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "app/operator_table.h"
#include "dlfl/errors.h"
#include "dlfl/memory.h"
#include "dlfl/stats.h"
#include "dlfl/validate.h"
#include "io/export.h"
#include "io/mesh_io.h"
#include "ops/size_guard.h"
#include "render/offscreen.h"      // --render
#include "render/texture_image.h"  // --render --mode textured
#include "texture/cli_texture.h"   // --texture, --synthesize-tiles

namespace topmod {
namespace {

constexpr int kExitDone = 0;
constexpr int kExitRefused = 1;
constexpr int kExitUsage = 2;

const char* const kUsage =
    "usage: topmod-cli [INPUT | --primitive NAME[:k=v,...]] [--weld EPS] [--op NAME[:k=v,...]]...\n"
    "                  [-o OUTPUT] [--stats] [--time] [--list-ops [--json]]\n"
    "\n"
    "  INPUT                 a mesh file: .obj, .off, .dlfl, .gltf, .glb, .stl or .ply\n"
    "                        (without INPUT or --primitive: an empty mesh)\n"
    "  --primitive NAME:...  start from a primitive (see the Primitives of --list-ops)\n"
    "  --weld EPS            when reading INPUT, merge vertices closer than EPS\n"
    "  --op NAME:k=v,...     apply an operator; repeat to apply several, in order\n"
    "  -o, --output OUTPUT   write the result (.obj, .off, .dlfl, .gltf, .glb, .stl, .ply)\n"
    "  --stats               print the result's statistics as one JSON object\n"
    "  --time                add the time of each step (milliseconds) to that object\n"
    "  --max-faces N         refuse an operator whose result would have more than N faces\n"
    "                        (estimated before it runs; default 50000000, 0: no limit)\n"
    "  --list-ops            list every operator with its parameters; --json for JSON\n"
    "  --render OUT.png      draw the result off screen (OSMesa) into a PNG, with\n"
    "     [--view front|back|left|right|side|top|bottom|iso] [--size WxH] [--mode smooth|flat|wire|textured]\n"
    "     [--ids]  (textured: the image of --texture, of the output, or of INPUT's .mtl map_Kd;\n"
    "               --ids: vertex, edge and face numbers drawn as labels)\n"
    "  --texture IMAGE       the image the output's texture coordinates use (.obj: map_Kd of a .mtl\n"
    "                        written beside it; .gltf: referred to; .glb: embedded); after tile-texture\n"
    "                        without --texture, an atlas is made beside the output (OUTPUT_atlas.png)\n"
    "  --normals none|flat|smooth|crease=DEG\n"
    "                        the normals written to .obj, .gltf/.glb and .ply, computed from the\n"
    "                        result (default crease=30: smooth across edges whose faces meet at\n"
    "                        less than DEG degrees, split at sharper ones)\n"
    "  --ascii               write .stl and .ply as text rather than binary\n"
    "  --up y|z              the up axis of .stl and .ply files read and written (default z:\n"
    "                        written (x, y, z) -> (x, -z, y), read back the other way; y: as they are)\n"
    "  --synthesize-tiles IN.png[:n=2,seed=1,tile=T]\n"
    "                        make tile-texture's atlas from an image into -o OUT.png (nothing else)\n"
    "  -h, --help            this text\n"
    "\n"
    "Elements are numbered by rank among the live ones (face=3, edge=7, vertex=4);\n"
    "a corner is f1=FACE,c1=K: the K-th corner walking FACE from its first corner.\n"
    "Exit status: 0 done, 1 an operator refused its input, 2 a bad file or bad usage.\n";

// Bad usage or a bad file: exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string input;
  std::string primitive;
  std::optional<double> weld;
  std::vector<std::string> ops;
  std::string output;
  bool stats = false, time = false, list_ops = false, json = false, help = false;
  // Texturing (src/texture): --texture, --ascii, --synthesize-tiles.
  std::string texture, synthesize;
  bool ascii = false;
  UpAxis up = UpAxis::z;  // --up: STL and PLY, read and written
  WriteOptions normals;   // --normals: only its normals and crease_angle are used
  // --render and its options (the off-screen renderer of src/render).
  std::string render, render_view, render_size, render_mode;
  bool render_ids = false;
};

// One entry per flag: a new flag (say --render) is one more entry here and one more
// step in run() below.
struct Flag {
  std::vector<std::string> names;
  const char* value;  // the value's name in messages; nullptr when the flag takes none
  std::function<void(Options&, const std::string&)> set;
};

double parse_weld(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != 0 || !(v >= 0) || v > 1e300)
    throw UsageError("--weld " + text + " is invalid: expected a distance >= 0");
  return v;
}

double parse_max_faces(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != 0 || !(v >= 0) || v > 1e15 || v != std::floor(v))
    throw UsageError("--max-faces " + text + " is invalid: expected a whole number of faces >= 0");
  return v;
}

const std::vector<Flag>& flags() {
  static const std::vector<Flag> table{
      {{"--primitive"},
       "NAME[:k=v,...]",
       [](Options& o, const std::string& v) {
         if (!o.primitive.empty()) throw UsageError("--primitive is given twice");
         o.primitive = v;
       }},
      {{"--weld"}, "EPS", [](Options& o, const std::string& v) { o.weld = parse_weld(v); }},
      {{"--op"}, "NAME[:k=v,...]", [](Options& o, const std::string& v) { o.ops.push_back(v); }},
      {{"-o", "--output"},
       "OUTPUT",
       [](Options& o, const std::string& v) {
         if (!o.output.empty()) throw UsageError("-o is given twice");
         o.output = v;
       }},
      {{"--stats"}, nullptr, [](Options& o, const std::string&) { o.stats = true; }},
      {{"--time"}, nullptr, [](Options& o, const std::string&) { o.time = true; }},
      {{"--max-faces"}, "N", [](Options&, const std::string& v) { set_max_result_faces(parse_max_faces(v)); }},
      {{"--list-ops"}, nullptr, [](Options& o, const std::string&) { o.list_ops = true; }},
      {{"--json"}, nullptr, [](Options& o, const std::string&) { o.json = true; }},
      {{"-h", "--help"}, nullptr, [](Options& o, const std::string&) { o.help = true; }},
      // ---- texturing and export ----
      {{"--texture"}, "IMAGE", [](Options& o, const std::string& v) { o.texture = v; }},
      {{"--ascii"}, nullptr, [](Options& o, const std::string&) { o.ascii = true; }},
      {{"--up"},
       "y|z",
       [](Options& o, const std::string& v) {
         if (v != "y" && v != "z") throw UsageError("--up " + v + " is invalid: expected y or z");
         o.up = v == "y" ? UpAxis::y : UpAxis::z;
       }},
      {{"--normals"},
       "none|flat|smooth|crease=DEG",
       [](Options& o, const std::string& v) {
         if (!parse_normals_option(v, o.normals))
           throw UsageError("--normals " + v + " is invalid: expected none, flat, smooth or crease=DEG (0 to 180)");
       }},
      {{"--synthesize-tiles"},
       "IN.png[:n=2,seed=1,tile=T]",
       [](Options& o, const std::string& v) { o.synthesize = v; }},
      // ---- off-screen rendering ----
      {{"--render"}, "OUT.png", [](Options& o, const std::string& v) { o.render = v; }},
      {{"--view"}, "VIEW", [](Options& o, const std::string& v) { o.render_view = v; }},
      {{"--size"}, "WxH", [](Options& o, const std::string& v) { o.render_size = v; }},
      {{"--mode"}, "MODE", [](Options& o, const std::string& v) { o.render_mode = v; }},
      {{"--ids"}, nullptr, [](Options& o, const std::string&) { o.render_ids = true; }},
  };
  return table;
}

Options parse_arguments(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() > 1 && arg[0] == '-') {
      // "--flag=value" and "--flag value" both work.
      std::string name = arg, value;
      bool inline_value = false;
      if (size_t eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
        inline_value = true;
      }
      const Flag* flag = nullptr;
      for (const auto& f : flags())
        for (const auto& n : f.names)
          if (n == name) flag = &f;
      if (!flag) throw UsageError("unknown option '" + name + "' (see --help)");
      if (flag->value && !inline_value) {
        if (i + 1 >= argc) throw UsageError(name + " needs a value: " + name + " " + flag->value);
        value = argv[++i];
      } else if (!flag->value && inline_value) {
        throw UsageError(name + " takes no value");
      }
      flag->set(o, value);
      continue;
    }
    if (!o.input.empty()) throw UsageError("more than one input file: '" + o.input + "' and '" + arg + "'");
    o.input = arg;
  }
  if (!o.input.empty() && !o.primitive.empty()) throw UsageError("give an input file or --primitive, not both");
  if (o.weld && o.input.empty()) throw UsageError("--weld applies to reading an input file, and none is given");
  if (o.json && !o.list_ops) throw UsageError("--json goes with --list-ops (--stats always prints JSON)");
  return o;
}

// One operator call, resolved before any work so that a misspelt name late in the
// list is reported at once.
struct OpCall {
  std::string text;  // as given
  const OperatorSpec* spec = nullptr;
  std::map<std::string, std::string> raw;
};

OpCall resolve(const Registry& reg, const std::string& text, bool primitive) {
  OpCall call;
  call.text = text;
  std::string name;
  try {
    std::tie(name, call.raw) = split_op_argument(text);
  } catch (const InvalidInput& e) {
    throw UsageError(e.what());
  }
  if (name.empty()) throw UsageError("'" + text + "' names no operator");
  call.spec = reg.find(name);
  if (!call.spec)
    throw UsageError("unknown " + std::string(primitive ? "primitive" : "operator") + " '" + name +
                     "' (--list-ops lists them)");
  if (primitive && !call.spec->creates_mesh)
    throw UsageError("'" + name + "' is not a primitive (it changes a mesh; use --op " + name + ")");
  return call;
}

// A refusal by an operator: exit 1.
struct Refusal {
  std::string message;
};

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

// Parses the call's parameters against the current mesh and runs it. With
// `keep_on_refusal` the registry restores the mesh if the operator throws; without it the
// mesh is left as the operator left it (no copy of the input is made first), for a run
// that discards the mesh after a refusal anyway.
OperatorResult apply(const OpCall& call, Mesh& mesh, bool keep_on_refusal) {
  const std::string& name = call.spec->name;
  auto named = [&](const std::string& what) { return what.rfind(name + ":", 0) == 0 ? what : name + ": " + what; };
  try {
    ParamValues values = parse_params(*call.spec, mesh, call.raw);
    if (!keep_on_refusal) return call.spec->run(mesh, values, OperatorContext{});
    return run_operator(*call.spec, mesh, values);
  } catch (const InvalidInput& e) {
    throw Refusal{named(e.what())};
  } catch (const PreconditionError& e) {
    throw Refusal{named(e.what())};
  } catch (const Cancelled& e) {
    throw Refusal{named(e.what())};
  }
}

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Timings {
  double read = 0, write = 0;
  std::vector<double> ops;
};

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\t':
        o += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

std::string json_histogram(const std::map<uint32_t, size_t>& h) {
  std::ostringstream o;
  o << "{";
  bool first = true;
  for (const auto& [k, n] : h) {
    o << (first ? "" : ", ") << "\"" << k << "\": " << n;
    first = false;
  }
  o << "}";
  return o.str();
}

std::string json_ms(double v) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(3);
  o << v;
  return o.str();
}

std::string timings_json(const Timings& t) {
  std::ostringstream o;
  o << "{\"read\": " << json_ms(t.read) << ", \"ops\": [";
  for (size_t i = 0; i < t.ops.size(); ++i) o << (i ? ", " : "") << json_ms(t.ops[i]);
  o << "], \"write\": " << json_ms(t.write) << "}";
  return o.str();
}

// The --stats object. `refused` names the operator that stopped the run, if any.
std::string stats_json(const Mesh& mesh, const Timings* timings, const std::string& refused, size_t refused_index) {
  // Both only read the mesh: the check runs on a second core while the counts are made.
  ValidationReport report;
  std::thread checker([&] { report = validate(mesh); });
  MeshStats s;
  try {
    s = compute_stats(mesh);
  } catch (...) {
    checker.join();
    throw;
  }
  checker.join();
  std::ostringstream o;
  o << "{\n";
  o << "  \"vertices\": " << s.vertices << ",\n";
  o << "  \"edges\": " << s.edges << ",\n";
  o << "  \"faces\": " << s.faces << ",\n";
  o << "  \"corners\": " << s.corners << ",\n";
  o << "  \"components\": " << s.components << ",\n";
  o << "  \"genus\": " << s.genus << ",\n";
  o << "  \"component_genus\": [";
  for (size_t i = 0; i < s.component_genus.size(); ++i) o << (i ? ", " : "") << s.component_genus[i];
  o << "],\n";
  o << "  \"euler\": " << s.euler << ",\n";
  o << "  \"point_spheres\": " << s.point_spheres << ",\n";
  o << "  \"boundary_faces\": " << s.boundary_faces << ",\n";
  o << "  \"face_degrees\": " << json_histogram(s.face_degrees) << ",\n";
  o << "  \"valences\": " << json_histogram(s.valences) << ",\n";
  o << "  \"valid\": " << (report.ok() ? "true" : "false");
  if (!report.ok()) {
    o << ",\n  \"problems\": [";
    for (size_t i = 0; i < report.problems.size(); ++i) o << (i ? ", " : "") << json_string(report.problems[i]);
    o << "]";
  }
  if (!refused.empty())
    o << ",\n  \"refused_op\": {\"index\": " << refused_index << ", \"name\": " << json_string(refused) << "}";
  if (timings) o << ",\n  \"timings_ms\": " << timings_json(*timings);
  o << "\n}\n";
  return o.str();
}

void warn(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "topmod-cli: warning: " << one_line(w) << "\n";
}

int run(int argc, char** argv) {
  const Options opt = parse_arguments(argc, argv);
  if (opt.help) {
    std::cout << kUsage;
    return kExitDone;
  }
  const Registry& reg = operator_registry();
  if (opt.list_ops) {
    std::cout << describe_registry(reg, opt.json);
    return kExitDone;
  }

  // ---- texturing: --synthesize-tiles makes an image and nothing else ----
  if (!opt.synthesize.empty()) {
    if (!opt.input.empty() || !opt.primitive.empty() || !opt.ops.empty() || opt.stats)
      throw UsageError("--synthesize-tiles makes an image: give it only with -o OUT.png");
    if (opt.output.empty()) throw UsageError("--synthesize-tiles needs -o OUT.png");
    try {
      synthesize_tiles_file(opt.synthesize, opt.output);
    } catch (const InvalidInput& e) {
      std::cerr << "topmod-cli: error: synthesize-tiles: " << one_line(e.what()) << "\n";
      return kExitRefused;
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
    return kExitDone;
  }
  OutputTexturing texturing;  // what the texturing operators of the run did

  std::optional<OpCall> primitive;
  if (!opt.primitive.empty()) primitive = resolve(reg, opt.primitive, true);
  std::vector<OpCall> calls;
  for (const auto& text : opt.ops) calls.push_back(resolve(reg, text, false));

  Timings timings;
  Mesh mesh;
  std::string input_mtllib;  // for --render --mode textured

  // The source: a file, a primitive or nothing (an empty mesh).
  auto t0 = Clock::now();
  if (!opt.input.empty()) {
    ReadOptions ro;
    if (opt.weld) ro.weld_epsilon = *opt.weld;
    ro.up = opt.up;
    try {
      ReadResult r = read_mesh(opt.input, ro);
      warn(r.warnings);
      mesh = std::move(r.mesh);
      input_mtllib = r.mtllib;
    } catch (const Error& e) {
      // IoError, or anything else a reader lets through: the file is bad.
      throw UsageError(e.what());
    }
  } else if (primitive) {
    try {
      apply(*primitive, mesh, false);  // a refusal ends the run before anything else
    } catch (const Refusal& r) {
      std::cerr << "topmod-cli: error: " << one_line(r.message) << "\n";
      return kExitRefused;
    }
  }
  timings.read = ms_since(t0);

  // The operators, in order. The first refusal stops the run: nothing is written, and
  // --stats describes the mesh as it was before the refused operator. Only that needs
  // the mesh restored after a refusal, so only --stats pays for the copy of each input.
  for (size_t i = 0; i < calls.size(); ++i) {
    t0 = Clock::now();
    try {
      OperatorResult r = apply(calls[i], mesh, opt.stats);
      texturing.note(*calls[i].spec, calls[i].raw, mesh);
      if (!r.message.empty()) std::cerr << "topmod-cli: " << calls[i].spec->name << ": " << one_line(r.message) << "\n";
    } catch (const Refusal& r) {
      std::cerr << "topmod-cli: error: " << one_line(r.message) << "\n";
      if (opt.stats) std::cout << stats_json(mesh, nullptr, calls[i].spec->name, i);
      return kExitRefused;
    }
    timings.ops.push_back(ms_since(t0));
  }

  std::string output_image;  // the image the written output refers to, if any
  if (!opt.output.empty()) {
    t0 = Clock::now();
    try {
      WriteOptions wo;
      wo.ascii = opt.ascii;
      wo.up = opt.up;
      wo.normals = opt.normals.normals;
      wo.crease_angle = opt.normals.crease_angle;
      wo.texture_image = texturing.image_for(opt.output, opt.texture, mesh);  // may write an atlas
      output_image = wo.texture_image;
      warn(export_mesh(opt.output, mesh, wo));  // with an OBJ's materials: its .mtl and images
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
    timings.write = ms_since(t0);
  }

  // ---- off-screen rendering of the result ----
  if (!opt.render.empty()) {
    try {
      RenderOptions ro = parse_render_options(opt.render_view, opt.render_size, opt.render_mode);
      ro.style.show_ids = opt.render_ids;
      if (ro.style.mode == ShadeMode::Textured) {
        // The image: --texture, else the one the output refers to (relative to its
        // folder), else INPUT's material library; without one, a checker and a note.
        const size_t slash = opt.output.find_last_of('/');
        std::string image = opt.texture;
        if (image.empty() && !output_image.empty())
          image = output_image[0] == '/' || slash == std::string::npos ? output_image
                                                                       : opt.output.substr(0, slash + 1) + output_image;
        if (!image.empty()) {
          ro.style.texture = std::make_shared<const RgbaImage>(read_image(image));
        } else {
          MeshTexture t;
          if (!opt.input.empty())
            t = load_mesh_texture(mesh, opt.input, input_mtllib);
          else
            t.message = "textured display: no image (give --texture IMAGE); showing a checker pattern instead";
          ro.style.texture = t.image;
          if (!t.image) std::cerr << "topmod-cli: " << t.message << "\n";
        }
      }
      render_to_png(mesh, ro, opt.render);
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
  } else if (!opt.render_view.empty() || !opt.render_size.empty() || !opt.render_mode.empty() || opt.render_ids) {
    throw UsageError("--view, --size, --mode and --ids go with --render OUT.png");
  }

  if (opt.stats)
    std::cout << stats_json(mesh, opt.time ? &timings : nullptr, "", 0);
  else if (opt.time)
    std::cout << "{\"timings_ms\": " << timings_json(timings) << "}\n";
  return kExitDone;
}

}  // namespace
}  // namespace topmod

int main(int argc, char** argv) {
  topmod::retain_freed_memory();  // repeated steps reuse mapped pages (dlfl/memory.h)
  try {
    return topmod::run(argc, argv);
  } catch (const topmod::UsageError& e) {
    std::cerr << "topmod-cli: error: " << topmod::one_line(e.what()) << "\n";
    return topmod::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "topmod-cli: error: internal error: " << topmod::one_line(e.what()) << "\n";
    return topmod::kExitRefused;
  }
}
