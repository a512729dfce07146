#include "ops/registry.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "ops/size_guard.h"

namespace topmod {

// ---- Registry ------------------------------------------------------------------------------

namespace {
// "extrude-cubical" -> "Extrude cubical".
std::string label_from_name(const std::string& name) {
  std::string l = name;
  std::replace(l.begin(), l.end(), '-', ' ');
  if (!l.empty() && l[0] >= 'a' && l[0] <= 'z') l[0] = char(l[0] - 'a' + 'A');
  return l;
}
}  // namespace

const ParamSpec* OperatorSpec::find_param(const std::string& key) const {
  for (const auto& p : params)
    if (p.name == key) return &p;
  for (const auto& p : params)
    for (const auto& a : p.aliases)
      if (a == key) return &p;
  return nullptr;
}

namespace {
std::atomic<double> g_max_result_faces{kDefaultMaxResultFaces};

std::string count_text(double n) {
  std::string digits = std::to_string(static_cast<unsigned long long>(n));
  for (int i = int(digits.size()) - 3; i > 0; i -= 3) digits.insert(size_t(i), ",");
  return digits;
}
}  // namespace

void set_max_result_faces(double faces) { g_max_result_faces = faces; }
double max_result_faces() { return g_max_result_faces; }

void Registry::add(OperatorSpec spec) {
  if (spec.label.empty()) spec.label = label_from_name(spec.name);
  // The size guard (ops/size_guard.h) in front of the operator's own run.
  if (spec.estimate_faces && spec.run) {
    spec.run = [name = spec.name, estimate = spec.estimate_faces, run = std::move(spec.run)](
                   Mesh& m, const ParamValues& v, const OperatorContext& ctx) {
      const double limit = max_result_faces();
      if (limit > 0) {
        const double faces = estimate(m, v);
        if (faces > limit)
          throw InvalidInput(
              name + ": the result would have about " + count_text(faces) + " faces, more than the limit of " +
              count_text(limit) +
              " (set by topmod-cli --max-faces and in the modeler's Preferences); the mesh is unchanged");
      }
      return run(m, v, ctx);
    };
  }
  for (auto& p : spec.params) complete_param(p);
  // A key (or alias) may name one parameter only.
  std::map<std::string, int> keys;
  for (const auto& p : spec.params) {
    ++keys[p.name];
    if (!p.face_key.empty()) ++keys[p.face_key];
    for (const auto& a : p.aliases) ++keys[a];
  }
  for (const auto& [k, n] : keys)
    if (n > 1) throw std::logic_error("operator '" + spec.name + "': parameter key '" + k + "' is declared twice");
  std::vector<std::string> names = spec.aliases;
  names.push_back(spec.name);
  for (const auto& n : names)
    if (index_.count(n)) throw std::logic_error("operator '" + n + "' is registered twice");
  specs_.push_back(std::move(spec));
  for (const auto& n : names) index_[n] = specs_.size() - 1;
}

const OperatorSpec* Registry::find(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? nullptr : &specs_[it->second];
}

// ---- parsing ----------------------------------------------------------------------------------

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : s) {
    if (ch == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

struct Parser {
  const OperatorSpec& spec;
  const Mesh& mesh;

  [[noreturn]] void fail(const ParamSpec& p, const std::string& text, const std::string& why) const {
    throw InvalidInput(InvalidInput::Problem::Value, spec.name, p.name, text, why);
  }

  double number(const ParamSpec& p, const std::string& text) const {
    const std::string t = trim(text);
    if (t.empty()) fail(p, text, "expected a number");
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(t.c_str(), &end);
    if (*end != 0 || errno == ERANGE || !std::isfinite(v)) fail(p, text, "expected a number");
    return v;
  }

  long integer(const ParamSpec& p, const std::string& text) const {
    const std::string t = trim(text);
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end != 0 || errno == ERANGE) fail(p, text, "expected an integer");
    return v;
  }

  uint32_t element_rank(const ParamSpec& p, const std::string& text, size_t count, const char* kind) const {
    long r = integer(p, text);
    if (r < 0 || size_t(r) >= count)
      fail(p, text,
           std::string("there is no ") + kind + " " + std::to_string(r) + " (the mesh has " + std::to_string(count) +
               " " + kind + (count == 1 ? "" : "s") + ")");
    return uint32_t(r);
  }

  // Live handles in storage order, to map ranks in one pass.
  template <class Id, class Range>
  static std::vector<Id> live(Range range) {
    std::vector<Id> v;
    for (Id x : range) v.push_back(x);
    return v;
  }

  ParamValue parse(const ParamSpec& p, const std::string& text) const {
    switch (p.type) {
      case ParamType::Int: {
        long v = integer(p, text);
        if (double(v) < p.min || double(v) > p.max) fail(p, text, "expected " + range_text(p));
        return v;
      }
      case ParamType::Double: {
        double v = number(p, text);
        if (v < p.min || v > p.max) fail(p, text, "expected " + range_text(p));
        return v;
      }
      case ParamType::Bool: {
        const std::string t = trim(text);
        if (t == "1" || t == "true" || t == "yes" || t == "on") return true;
        if (t == "0" || t == "false" || t == "no" || t == "off") return false;
        fail(p, text, "expected true or false");
      }
      case ParamType::Choice: {
        const std::string t = trim(text);
        for (const auto& c : p.choices)
          if (c == t) return t;
        std::string all;
        for (const auto& c : p.choices) all += (all.empty() ? "" : ", ") + c;
        fail(p, text, "expected one of " + all);
      }
      case ParamType::String:
        return text;
      case ParamType::Vec3: {
        auto parts = split(text, ';');
        if (parts.size() == 1 && p.scalar_ok) {
          double s = number(p, parts[0]);
          if (s < p.min || s > p.max) fail(p, text, "expected " + range_text(p));
          return Vec3{s, s, s};
        }
        if (parts.size() != 3) fail(p, text, p.scalar_ok ? "expected x;y;z or one number" : "expected x;y;z");
        Vec3 v{number(p, parts[0]), number(p, parts[1]), number(p, parts[2])};
        for (int i = 0; i < 3; ++i)
          if (v[i] < p.min || v[i] > p.max) fail(p, text, "each component must be " + range_text(p));
        return v;
      }
      case ParamType::Face:
      case ParamType::Faces: {
        auto faces = live<FaceId>(mesh.faces());
        std::vector<FaceId> out;
        // A boundary face is a hole of an open mesh, not surface to work on: "all" means
        // the surface's faces, and a hole named is refused.
        if (p.type == ParamType::Faces && trim(text) == "all") {
          std::erase_if(faces, [&](FaceId f) { return mesh.is_boundary(f); });
          return faces;
        }
        auto parts = split(text, ';');
        if (p.type == ParamType::Face && parts.size() != 1) fail(p, text, "expected one face number");
        for (const auto& s : parts) {
          out.push_back(faces[element_rank(p, s, faces.size(), "face")]);
          if (mesh.is_boundary(out.back()))
            fail(p, text,
                 "face " + trim(s) + " is a boundary face (a hole of the open mesh); pick a face of the surface");
        }
        for (size_t i = 0; i < out.size(); ++i)
          for (size_t j = i + 1; j < out.size(); ++j)
            if (out[i] == out[j]) fail(p, text, "face " + trim(parts[j]) + " is listed twice");
        return out;
      }
      case ParamType::Edge:
      case ParamType::Edges: {
        auto edges = live<EdgeId>(mesh.edges());
        std::vector<EdgeId> out;
        if (p.type == ParamType::Edges && trim(text) == "all") return edges;
        auto parts = split(text, ';');
        if (p.type == ParamType::Edge && parts.size() != 1) fail(p, text, "expected one edge number");
        for (const auto& s : parts) out.push_back(edges[element_rank(p, s, edges.size(), "edge")]);
        return out;
      }
      case ParamType::Vertex:
      case ParamType::Vertices: {
        auto verts = live<VertexId>(mesh.vertices());
        std::vector<VertexId> out;
        if (p.type == ParamType::Vertices && trim(text) == "all") return verts;
        auto parts = split(text, ';');
        if (p.type == ParamType::Vertex && parts.size() != 1) fail(p, text, "expected one vertex number");
        for (const auto& s : parts) out.push_back(verts[element_rank(p, s, verts.size(), "vertex")]);
        return out;
      }
      case ParamType::Corner:
      case ParamType::Corners: {
        auto faces = live<FaceId>(mesh.faces());
        std::vector<CornerPick> out;
        for (const auto& s : split(text, ';')) {
          auto fc = split(s, '.');
          if (fc.size() != 2) fail(p, text, "expected face.corner");
          out.push_back(corner(p, fc[0], fc[1], faces));
        }
        return out;
      }
    }
    fail(p, text, "unknown parameter type");
  }

  CornerPick corner(const ParamSpec& p, const std::string& face_text, const std::string& corner_text,
                    const std::vector<FaceId>& faces) const {
    CornerPick pick;
    // A bad face number is reported under the face's own key (f1=, not c1=).
    ParamSpec face_param = p;
    if (!p.face_key.empty()) face_param.name = p.face_key;
    pick.face = faces[element_rank(face_param, face_text, faces.size(), "face")];
    long c = integer(p, corner_text);
    const uint32_t deg = mesh.degree(pick.face);
    if (c < 0 || uint32_t(c) >= deg)
      fail(p, corner_text,
           "face " + trim(face_text) + " has " + std::to_string(deg) + " corner(s), numbered 0.." +
               std::to_string(deg - 1));
    pick.index = uint32_t(c);
    pick.corner = mesh.corner_at(pick.face, pick.index);
    return pick;
  }
};

}  // namespace

ParamValues parse_params(const OperatorSpec& spec, const Mesh& mesh,
                         const std::map<std::string, std::string>& given_raw) {
  Parser parser{spec, mesh};
  ParamValues values;
  // Keys: the parameter names, their aliases (face= for faces=) and the face keys of corner
  // parameters. An alias is read as its parameter's name; giving both is refused.
  std::map<std::string, std::string> raw;
  for (const auto& [key, text] : given_raw) {
    const ParamSpec* p = nullptr;
    for (const auto& q : spec.params)
      if (q.name == key || (q.type == ParamType::Corner && q.face_key == key)) p = &q;
    if (!p) {
      for (const auto& q : spec.params)
        for (const auto& a : q.aliases)
          if (a == key) p = &q;
      if (p) {
        if (given_raw.count(p->name))
          throw InvalidInput(InvalidInput::Problem::Both, spec.name, p->name, text,
                             "give " + p->name + "= or " + key + "=, not both");
        raw[p->name] = text;
        continue;
      }
    }
    if (!p) {
      std::string names;
      for (const auto& q : spec.params) {
        if (q.type == ParamType::Corner) names += (names.empty() ? "" : ", ") + q.face_key;
        names += (names.empty() ? "" : ", ") + q.name;
      }
      throw InvalidInput(InvalidInput::Problem::Unknown, spec.name, key, text,
                         names.empty() ? "it takes none" : "it takes " + names);
    }
    raw[key] = text;
  }
  for (const auto& p : spec.params) {
    if (p.type == ParamType::Corner) {
      auto fi = raw.find(p.face_key);
      auto ci = raw.find(p.name);
      if (fi == raw.end() || ci == raw.end()) {
        if (p.required)
          throw InvalidInput(InvalidInput::Problem::Missing, spec.name, p.face_key + "= and " + p.name, "",
                             p.description);
        values.set(p.name, std::vector<CornerPick>{}, false);
        continue;
      }
      std::vector<FaceId> faces;
      for (FaceId f : mesh.faces()) faces.push_back(f);
      values.set(p.name, std::vector<CornerPick>{parser.corner(p, fi->second, ci->second, faces)});
      continue;
    }
    auto it = raw.find(p.name);
    if (it != raw.end()) {
      values.set(p.name, parser.parse(p, it->second));
    } else if (p.required) {
      throw InvalidInput(InvalidInput::Problem::Missing, spec.name, p.name, "", p.description);
    } else if (!p.default_value.empty()) {
      values.set(p.name, parser.parse(p, p.default_value), false);
    } else {
      // Optional element lists default to empty.
      switch (p.type) {
        case ParamType::Face:
        case ParamType::Faces:
          values.set(p.name, std::vector<FaceId>{}, false);
          break;
        case ParamType::Edge:
        case ParamType::Edges:
          values.set(p.name, std::vector<EdgeId>{}, false);
          break;
        case ParamType::Vertex:
        case ParamType::Vertices:
          values.set(p.name, std::vector<VertexId>{}, false);
          break;
        case ParamType::Corners:
          values.set(p.name, std::vector<CornerPick>{}, false);
          break;
        case ParamType::String:
          values.set(p.name, std::string{}, false);
          break;
        default:
          break;
      }
    }
  }
  return values;
}

std::pair<std::string, std::map<std::string, std::string>> split_op_argument(const std::string& arg) {
  std::pair<std::string, std::map<std::string, std::string>> r;
  size_t colon = arg.find(':');
  r.first = trim(arg.substr(0, colon));
  if (colon == std::string::npos) return r;
  for (const auto& kv : split(arg.substr(colon + 1), ',')) {
    if (trim(kv).empty()) continue;
    size_t eq = kv.find('=');
    if (eq == std::string::npos) throw InvalidInput(r.first + ": '" + kv + "' is not of the form key=value");
    r.second[trim(kv.substr(0, eq))] = trim(kv.substr(eq + 1));
  }
  return r;
}

OperatorResult run_operator(const OperatorSpec& spec, Mesh& mesh, const ParamValues& values,
                            const OperatorContext& ctx) {
  Mesh backup = mesh;
  try {
    return spec.run(mesh, values, ctx);
  } catch (...) {
    mesh = std::move(backup);
    throw;
  }
}

// ---- description ----------------------------------------------------------------------------

namespace {
std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o;
}
std::string num(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}
}  // namespace

std::string describe_registry(const Registry& reg, bool json) {
  std::ostringstream o;
  if (json) {
    o << "[";
    bool first_op = true;
    for (const auto& s : reg.all()) {
      o << (first_op ? "\n" : ",\n") << "  {\"name\": \"" << s.name << "\", \"category\": \"" << json_escape(s.category)
        << "\", \"group\": \"" << json_escape(s.group) << "\", \"description\": \"" << json_escape(s.description)
        << "\", \"creates_mesh\": " << (s.creates_mesh ? "true" : "false") << ", \"label\": \"" << json_escape(s.label)
        << "\", \"aliases\": [";
      for (size_t i = 0; i < s.aliases.size(); ++i) o << (i ? ", " : "") << "\"" << s.aliases[i] << "\"";
      o << "], \"params\": [";
      for (size_t i = 0; i < s.params.size(); ++i) {
        const auto& p = s.params[i];
        o << (i ? ", " : "") << "{\"name\": \"" << p.name << "\", \"type\": \"" << param_type_name(p.type)
          << "\", \"default\": \"" << json_escape(p.default_value)
          << "\", \"required\": " << (p.required ? "true" : "false") << ", \"description\": \""
          << json_escape(p.description) << "\"";
        if (p.has_range()) o << ", \"min\": " << num(p.min) << ", \"max\": " << num(p.max);
        if (!p.choices.empty()) {
          o << ", \"choices\": [";
          for (size_t j = 0; j < p.choices.size(); ++j) o << (j ? ", " : "") << "\"" << p.choices[j] << "\"";
          o << "]";
        }
        if (!p.face_key.empty()) o << ", \"face_key\": \"" << p.face_key << "\"";
        o << ", \"label\": \"" << json_escape(p.label) << "\", \"python_name\": \"" << p.python_name << "\"";
        if (p.has_range())
          o << ", \"soft_min\": " << num(p.soft_min) << ", \"soft_max\": " << num(p.soft_max)
            << ", \"step\": " << num(p.step);
        if (pick_count(p.type) >= 0) o << ", \"pick_count\": " << pick_count(p.type);
        o << ", \"aliases\": [";
        for (size_t j = 0; j < p.aliases.size(); ++j) o << (j ? ", " : "") << "\"" << p.aliases[j] << "\"";
        o << "]}";
      }
      o << "]}";
      first_op = false;
    }
    o << "\n]\n";
    return o.str();
  }
  std::string category;
  for (const auto& s : reg.all()) {
    if (s.category != category) {
      category = s.category;
      o << "\n[" << category << "]\n";
    }
    o << "  " << s.name;
    if (!s.aliases.empty()) {
      o << " (also";
      for (const auto& a : s.aliases) o << " " << a;
      o << ")";
    }
    o << ": " << s.description << "\n";
    for (const auto& p : s.params) {
      o << "      " << (p.type == ParamType::Corner ? p.face_key + "=," : "") << p.name << "= "
        << param_type_name(p.type);
      if (!p.default_value.empty()) o << ", default " << p.default_value;
      if (p.required) o << ", required";
      if (p.has_range())
        o << ", range " << (p.type == ParamType::Int ? std::to_string(long(p.min)) : num(p.min)) << ".."
          << (p.type == ParamType::Int ? std::to_string(long(p.max)) : num(p.max));
      if (!p.choices.empty()) {
        o << ", one of";
        for (const auto& c : p.choices) o << " " << c;
      }
      o << ": " << p.description << "\n";
    }
  }
  return o.str();
}

std::string word_refusal(const InvalidInput& e, const OperatorSpec* spec, Wording wording) {
  if (wording == Wording::Cli || e.kind == InvalidInput::Problem::None) return e.what();
  const ParamSpec* p = spec ? spec->find_param(e.param) : nullptr;
  const std::string label = p ? p->label : e.param;
  switch (e.kind) {
    case InvalidInput::Problem::Value:
      return label + ": " + e.value + " is not valid: " + e.problem;
    case InvalidInput::Problem::Missing:
      return label + " is needed: " + (p ? "pick " + p->description : e.problem);
    case InvalidInput::Problem::Unknown:
      return "'" + e.param + "' is not a parameter of " + (spec ? spec->label : e.op);
    case InvalidInput::Problem::Both:
      return label + " is given twice";
    case InvalidInput::Problem::None:
      break;
  }
  return e.what();
}

OperatorSpec operator_spec(std::string category, OperatorName name, std::string description,
                           std::vector<ParamSpec> params, OperatorRun run) {
  OperatorSpec s;
  s.name = std::move(name.name);
  s.label = std::move(name.label);
  s.category = std::move(category);
  s.description = std::move(description);
  s.params = std::move(params);
  s.run = std::move(run);
  return s;
}

// ---- the core operators ------------------------------------------------------------------------

void register_core_operators(Registry& reg) {
  {
    OperatorSpec s =
        operator_spec("Core", {"create-vertex", "Create Vertex"}, "Add an isolated vertex (a point-sphere) at x, y, z",
                      {number("x", -1e300, 1e300, "x coordinate").with_default("0"),
                       number("y", -1e300, 1e300, "y coordinate").with_default("0"),
                       number("z", -1e300, 1e300, "z coordinate").with_default("0")},
                      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                        auto r = m.create_vertex({v.get_double("x"), v.get_double("y"), v.get_double("z")});
                        OperatorResult res;
                        res.vertices = {r.vertex};
                        res.faces = {r.face};
                        return res;
                      });
    s.estimate_faces = [](const Mesh& m, const ParamValues&) { return double(m.num_faces() + 1); };
    reg.add(std::move(s));
  }
  {
    OperatorSpec s = operator_spec(
        "Core", {"delete-vertex", "Delete Vertex"}, "Delete an isolated vertex (a point-sphere)",
        {vertex("v", "the vertex to delete")}, [](Mesh& m, const ParamValues& v, const OperatorContext&) {
          const VertexId vx = v.get_vertex("v");
          // Refused here so that the message names the vertex by the number the user gave.
          if (!m.is_point_sphere(vx))
            throw InvalidInput(
                InvalidInput::Problem::Value, "delete-vertex", "v", std::to_string(rank_of(m, vx)),
                "it still has " + std::to_string(m.valence(vx)) + " edge(s); only an isolated vertex can be deleted");
          m.delete_vertex(vx);
          return OperatorResult{};
        });
    s.estimate_faces = [](const Mesh& m, const ParamValues&) { return double(m.num_faces()); };
    reg.add(std::move(s));
  }
  {
    OperatorSpec s =
        operator_spec("Core", {"insert-edge", "Insert Edge"},
                      "Insert an edge between two corners: splits a face or merges two (a handle or a join)",
                      {corner("c1", "f1", "first corner: corner c1 of face f1"),
                       corner("c2", "f2", "second corner: corner c2 of face f2")},
                      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                        auto r = m.insert_edge(v.get_corner("c1").corner, v.get_corner("c2").corner);
                        OperatorResult res;
                        if (r.edge) {
                          res.edges = {r.edge};
                          res.faces = {r.face};
                          if (r.split) res.faces.push_back(r.other_face);
                        } else {
                          res.message = "the two corners are the same: nothing to do";
                        }
                        return res;
                      });
    s.estimate_faces = [](const Mesh& m, const ParamValues&) { return double(m.num_faces() + 1); };
    reg.add(std::move(s));
  }
  {
    OperatorSpec s =
        operator_spec("Core", {"delete-edge", "Delete Edge"},
                      "Delete an edge: merges its two faces or splits its face (the inverse of insert-edge)",
                      {edge("e", "the edge to delete"),
                       flag("cleanup", "remove the isolated vertices the deletion leaves").with_default("true")},
                      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                        auto r = m.delete_edge(v.get_edge("e"), v.get_bool("cleanup"));
                        OperatorResult res;
                        res.faces = {r.face};
                        if (r.split && m.is_alive(r.other_face)) res.faces.push_back(r.other_face);
                        return res;
                      });
    s.estimate_faces = [](const Mesh& m, const ParamValues&) { return double(m.num_faces() + 1); };
    reg.add(std::move(s));
  }
}

}  // namespace topmod
