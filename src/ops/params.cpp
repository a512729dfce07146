#include "ops/params.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <sstream>

namespace topmod {

const char* param_type_name(ParamType t) {
  switch (t) {
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "double";
    case ParamType::Bool:
      return "bool";
    case ParamType::Choice:
      return "choice";
    case ParamType::String:
      return "string";
    case ParamType::Vec3:
      return "vec3";
    case ParamType::Face:
      return "face";
    case ParamType::Faces:
      return "faces";
    case ParamType::Edge:
      return "edge";
    case ParamType::Edges:
      return "edges";
    case ParamType::Vertex:
      return "vertex";
    case ParamType::Vertices:
      return "vertices";
    case ParamType::Corner:
      return "corner";
    case ParamType::Corners:
      return "corners";
  }
  return "?";
}

PickKind pick_kind(ParamType t) {
  switch (t) {
    case ParamType::Face:
    case ParamType::Faces:
      return PickKind::Face;
    case ParamType::Edge:
    case ParamType::Edges:
      return PickKind::Edge;
    case ParamType::Vertex:
    case ParamType::Vertices:
      return PickKind::Vertex;
    case ParamType::Corner:
    case ParamType::Corners:
      return PickKind::Corner;
    default:
      return PickKind::None;
  }
}

int pick_count(ParamType t) {
  switch (t) {
    case ParamType::Face:
    case ParamType::Edge:
    case ParamType::Vertex:
    case ParamType::Corner:
      return 1;
    case ParamType::Faces:
    case ParamType::Edges:
    case ParamType::Vertices:
    case ParamType::Corners:
      return 0;
    default:
      return -1;
  }
}

// ---- declarations ------------------------------------------------------------------------

namespace {

ParamSpec declared(std::string name, ParamType type, std::string help) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = type;
  p.description = std::move(help);
  return p;
}

ParamSpec ranged_decl(std::string name, ParamType type, double min, double max, std::string help) {
  ParamSpec p = declared(std::move(name), type, std::move(help));
  p.min = min;
  p.max = max;
  return p;
}

ParamSpec element(std::string name, ParamType type, std::string help, const char* singular = nullptr) {
  ParamSpec p = declared(std::move(name), type, std::move(help));
  p.required = true;
  if (singular && p.name != singular) p.aliases.push_back(singular);
  return p;
}

bool is_python_keyword(const std::string& s) {
  static const std::array<const char*, 35> kKeywords = {
      "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
      "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
      "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
      "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield"};
  return std::find(kKeywords.begin(), kKeywords.end(), s) != kKeywords.end();
}

// A step that is a power of ten, about a two-hundredth of the span.
double slider_step(double span) {
  if (!(span > 0)) return 0.01;
  return std::pow(10.0, std::floor(std::log10(span / 200.0)));
}

}  // namespace

ParamSpec number(std::string name, double min, double max, std::string help) {
  return ranged_decl(std::move(name), ParamType::Double, min, max, std::move(help));
}
ParamSpec integer(std::string name, long min, long max, std::string help) {
  return ranged_decl(std::move(name), ParamType::Int, double(min), double(max), std::move(help));
}
ParamSpec flag(std::string name, std::string help) {
  return declared(std::move(name), ParamType::Bool, std::move(help));
}
ParamSpec vec3(std::string name, double min, double max, std::string help) {
  return ranged_decl(std::move(name), ParamType::Vec3, min, max, std::move(help));
}
ParamSpec choice(std::string name, std::vector<std::string> choices, std::string help) {
  ParamSpec p = declared(std::move(name), ParamType::Choice, std::move(help));
  p.choices = std::move(choices);
  return p;
}
ParamSpec text(std::string name, std::string help) {
  return declared(std::move(name), ParamType::String, std::move(help));
}
ParamSpec face(std::string name, std::string help) {
  return element(std::move(name), ParamType::Face, std::move(help));
}
ParamSpec faces(std::string name, std::string help) {
  return element(std::move(name), ParamType::Faces, std::move(help), "face");
}
ParamSpec edge(std::string name, std::string help) {
  return element(std::move(name), ParamType::Edge, std::move(help));
}
ParamSpec edges(std::string name, std::string help) {
  return element(std::move(name), ParamType::Edges, std::move(help), "edge");
}
ParamSpec vertex(std::string name, std::string help) {
  return element(std::move(name), ParamType::Vertex, std::move(help));
}
ParamSpec vertices(std::string name, std::string help) {
  return element(std::move(name), ParamType::Vertices, std::move(help), "vertex");
}
ParamSpec corner(std::string name, std::string face_key, std::string help) {
  ParamSpec p = element(std::move(name), ParamType::Corner, std::move(help));
  p.face_key = std::move(face_key);
  return p;
}
ParamSpec corners(std::string name, std::string help) {
  return element(std::move(name), ParamType::Corners, std::move(help), "corner");
}

void complete_param(ParamSpec& p) {
  if (p.label.empty()) {
    p.label = p.name;
    std::replace(p.label.begin(), p.label.end(), '-', ' ');
    if (!p.label.empty() && p.label[0] >= 'a' && p.label[0] <= 'z') p.label[0] = char(p.label[0] - 'a' + 'A');
  }
  if (p.python_name.empty()) {
    p.python_name = p.name;
    std::replace(p.python_name.begin(), p.python_name.end(), '-', '_');
    if (is_python_keyword(p.python_name)) p.python_name += "_";
  }
  if (p.has_range() && p.soft_min == 0 && p.soft_max == 0) {
    // The whole range unless it is a stand-in for "unbounded"; then a span around zero and
    // the default wide enough to hold the default ten times over, inside the hard range.
    double lo = p.min, hi = p.max;
    if (hi - lo > 1000) {
      double d = 0;
      if (!p.default_value.empty()) d = std::strtod(p.default_value.c_str(), nullptr);
      const double reach = 10 * std::max(1.0, std::abs(d));
      lo = std::max(p.min, std::min(0.0, d) - reach);
      hi = std::min(p.max, std::max(0.0, d) + reach);
    }
    p.soft_min = lo;
    p.soft_max = hi;
  }
  if (p.has_range() && p.step == 0) p.step = p.type == ParamType::Int ? 1.0 : slider_step(p.soft_max - p.soft_min);
}

std::vector<ParamSpec> joined(std::vector<ParamSpec> a, const std::vector<ParamSpec>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string number_text(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string range_text(const ParamSpec& p) {
  std::ostringstream o;
  o.precision(10);
  if (p.type == ParamType::Int)
    o << "an integer in " << long(p.min) << ".." << long(p.max);
  else
    o << "a number in [" << p.min << ", " << p.max << "]";
  return o.str();
}

void check_param_range(const std::string& op, const ParamSpec& spec, double value) {
  if (value >= spec.min && value <= spec.max) return;
  std::ostringstream o;
  o.precision(10);
  o << value;
  throw InvalidInput(InvalidInput::Problem::Value, op, spec.name, o.str(), "expected " + range_text(spec));
}

void check_param_range(const std::string& op, const std::string& key, double value, double min, double max,
                       ParamType type) {
  if (value >= min && value <= max) return;
  ParamSpec spec;
  spec.name = key;
  spec.type = type;
  spec.min = min;
  spec.max = max;
  check_param_range(op, spec, value);
}

// ---- ParamValues -----------------------------------------------------------------------

const ParamValue& ParamValues::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw InvalidInput("parameter '" + name + "' was not given");
  return it->second;
}
void ParamValues::set(const std::string& name, ParamValue v, bool given) {
  values_[name] = std::move(v);
  given_[name] = given;
}
bool ParamValues::given(const std::string& name) const {
  auto it = given_.find(name);
  return it != given_.end() && it->second;
}
long ParamValues::get_int(const std::string& n) const { return std::get<long>(at(n)); }
double ParamValues::get_double(const std::string& n) const {
  const ParamValue& v = at(n);
  if (auto* i = std::get_if<long>(&v)) return double(*i);
  return std::get<double>(v);
}
bool ParamValues::get_bool(const std::string& n) const { return std::get<bool>(at(n)); }
const std::string& ParamValues::get_string(const std::string& n) const { return std::get<std::string>(at(n)); }
Vec3 ParamValues::get_vec3(const std::string& n) const { return std::get<Vec3>(at(n)); }
const std::vector<FaceId>& ParamValues::get_faces(const std::string& n) const {
  return std::get<std::vector<FaceId>>(at(n));
}
const std::vector<EdgeId>& ParamValues::get_edges(const std::string& n) const {
  return std::get<std::vector<EdgeId>>(at(n));
}
const std::vector<VertexId>& ParamValues::get_vertices(const std::string& n) const {
  return std::get<std::vector<VertexId>>(at(n));
}
const std::vector<CornerPick>& ParamValues::get_corners(const std::string& n) const {
  return std::get<std::vector<CornerPick>>(at(n));
}
FaceId ParamValues::get_face(const std::string& n) const {
  const auto& v = get_faces(n);
  return v.empty() ? FaceId() : v.front();
}
EdgeId ParamValues::get_edge(const std::string& n) const {
  const auto& v = get_edges(n);
  return v.empty() ? EdgeId() : v.front();
}
VertexId ParamValues::get_vertex(const std::string& n) const {
  const auto& v = get_vertices(n);
  return v.empty() ? VertexId() : v.front();
}
CornerPick ParamValues::get_corner(const std::string& n) const {
  const auto& v = get_corners(n);
  return v.empty() ? CornerPick{} : v.front();
}

}  // namespace topmod
