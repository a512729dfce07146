#pragma once
// Operator parameters, each declared once.
//
// A parameter's declaration holds everything every front end needs: its key (the CLI's
// `name=`), the label a panel shows, its type, default, hard range (refused outside), soft
// range and step (a slider's span), help text, the keyword Python uses, other keys it
// answers to (`face=` for `faces=`), for elements what is picked and how many, and, when
// it belongs to an options struct, the field it fills. From that one declaration come the
// registry's ParamSpec (--list-ops, panels, tooltips), the parsing, the range check of the
// parsed text and the range check of a struct filled in C++ (`ParamSet<P>::check`), so a
// default or a range is written in exactly one place. Blender's bmesh operator table
// (bmesh_opdefines.cc) is the model: typed slots, declared once, driving UI and scripting.
//
//     const ParamSet<DomeExtrudeParams>& dome_params() {
//       static const auto set = ParamSet<DomeExtrudeParams>()
//           .add(&DomeExtrudeParams::height, number("height", -10, 100, "dome height"))
//           .add(&DomeExtrudeParams::twist, number("twist", -1, 1, "total twist"));
//       return set;
//     }
//     DomeExtrudeParams p = dome_params().read(values);   // parsed values -> struct
//     dome_params().check("extrude-dome", p);             // a struct built in C++
//
// The default of a field is the value the struct's default member initializer gives it
// (docs/operators.md's default); the declaration does not repeat it.
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "dlfl/errors.h"
#include "dlfl/mesh.h"

namespace topmod {

enum class ParamType {
  Int,
  Double,
  Bool,
  Choice,  // one of `choices`
  String,
  Vec3,   // "x;y;z"; a Vec3 parameter may also accept one number s meaning (s,s,s) if `scalar_ok`
  Face,   // a face number (its rank among live faces)
  Faces,  // "0;2;5" or "all"
  Edge,
  Edges,
  Vertex,
  Vertices,
  Corner,   // key `name` is the corner index in the face given by the key `face_key` ("f1=0,c1=2")
  Corners,  // "0.1;4.2": face.corner pairs
};

const char* param_type_name(ParamType t);

// What a user clicks to give an element parameter.
enum class PickKind { None, Face, Edge, Vertex, Corner };
PickKind pick_kind(ParamType t);
// How many elements a parameter takes: 1 for Face, Edge, Vertex and Corner, 0 for any
// number (Faces, Edges, Vertices, Corners), -1 for a parameter that is not an element.
int pick_count(ParamType t);

struct ParamSpec {
  std::string name;  // the key: `name=` on the CLI, kebab-case
  ParamType type = ParamType::Double;
  std::string description;            // one line, shown by --list-ops and as a GUI tooltip
  std::string default_value;          // as text; empty + required => must be given
  double min = -1e300, max = 1e300;   // Int, Double and Vec3 ranges (inclusive): refused outside
  std::vector<std::string> choices;   // for Choice
  std::string face_key;               // for Corner: the key holding the face number
  bool required = false;              // element parameters usually are
  bool scalar_ok = false;             // Vec3 accepts a single number
  std::string label;                  // what a panel shows ("Pinch center")
  std::string python_name;            // the keyword in Python (snake_case)
  double soft_min = 0, soft_max = 0;  // a slider's span, inside [min, max]
  double step = 0;                    // a slider's step (1 for Int)
  std::vector<std::string> aliases;   // other keys it answers to (`face` for `faces`)

  bool has_range() const {
    return (type == ParamType::Int || type == ParamType::Double || type == ParamType::Vec3) && min > -1e299;
  }

  // Modifiers for declarations that differ from what is derived.
  ParamSpec&& with_label(std::string l) && {
    label = std::move(l);
    return std::move(*this);
  }
  ParamSpec&& with_default(std::string d) && {
    default_value = std::move(d);
    return std::move(*this);
  }
  // The slider's span and step (the typed value may use the whole hard range).
  ParamSpec&& with_soft_range(double lo, double hi, double step_size) && {
    soft_min = lo;
    soft_max = hi;
    step = step_size;
    return std::move(*this);
  }
  ParamSpec&& with_scalar() && {
    scalar_ok = true;
    return std::move(*this);
  }
  ParamSpec&& with_python_name(std::string n) && {
    python_name = std::move(n);
    return std::move(*this);
  }
  ParamSpec&& optional() && {
    required = false;
    return std::move(*this);
  }
};

// The declarations. Label, Python name, soft range and step are derived from the name,
// range and default (a modifier above overrides them); element parameters are required
// unless made optional(); plural element parameters also answer to the singular key
// (`faces` to `face`, `edges` to `edge`, `vertices` to `vertex`).
ParamSpec number(std::string name, double min, double max, std::string help);
ParamSpec integer(std::string name, long min, long max, std::string help);
ParamSpec flag(std::string name, std::string help);
ParamSpec vec3(std::string name, double min, double max, std::string help);
ParamSpec choice(std::string name, std::vector<std::string> choices, std::string help);
ParamSpec text(std::string name, std::string help);
ParamSpec face(std::string name, std::string help);
ParamSpec faces(std::string name, std::string help);
ParamSpec edge(std::string name, std::string help);
ParamSpec edges(std::string name, std::string help);
ParamSpec vertex(std::string name, std::string help);
ParamSpec vertices(std::string name, std::string help);
// A corner picked as `face_key`=face, `name`=corner.
ParamSpec corner(std::string name, std::string face_key, std::string help);
ParamSpec corners(std::string name, std::string help);

// Fills the derived parts of a spec that were not given (label, Python name, soft range
// and step) once its range and default are known.
void complete_param(ParamSpec& p);

// A corner picked as (face, index of the corner walking the face from its first corner).
struct CornerPick {
  FaceId face;
  uint32_t index = 0;
  CornerId corner;
};

using ParamValue = std::variant<long, double, bool, std::string, Vec3, std::vector<FaceId>, std::vector<EdgeId>,
                                std::vector<VertexId>, std::vector<CornerPick>>;

// Parameter values after parsing and checking against the spec and the mesh.
class ParamValues {
 public:
  long get_int(const std::string& name) const;
  double get_double(const std::string& name) const;
  bool get_bool(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;  // String and Choice
  Vec3 get_vec3(const std::string& name) const;
  FaceId get_face(const std::string& name) const;
  EdgeId get_edge(const std::string& name) const;
  VertexId get_vertex(const std::string& name) const;
  CornerPick get_corner(const std::string& name) const;
  const std::vector<FaceId>& get_faces(const std::string& name) const;
  const std::vector<EdgeId>& get_edges(const std::string& name) const;
  const std::vector<VertexId>& get_vertices(const std::string& name) const;
  const std::vector<CornerPick>& get_corners(const std::string& name) const;
  // True when the user gave the parameter (rather than its default applying).
  bool given(const std::string& name) const;

  void set(const std::string& name, ParamValue v, bool given = true);

 private:
  const ParamValue& at(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, bool> given_;
};

// "a number in [0, 1]" / "an integer in 1..10": what a parameter's range accepts.
std::string range_text(const ParamSpec& p);
// A number as the registry writes it: the shortest text that reads back to the same double.
std::string number_text(double v);

// The one range check: refuses `value` outside [min, max] (or NaN) with an InvalidInput
// naming the operator, the parameter and its range, as data and as text. For checks of
// values that are not a declared parameter (a derived quantity), the second form.
void check_param_range(const std::string& op, const ParamSpec& spec, double value);
void check_param_range(const std::string& op, const std::string& key, double value, double min, double max,
                       ParamType type = ParamType::Double);

// The parameters of one options struct P, each bound to the field it fills.
template <class P>
class ParamSet {
 public:
  // A parameter filling `field`; its default is the field's value in P{}.
  template <class F>
  ParamSet&& add(F P::*field, ParamSpec spec) && {
    spec.default_value = default_text(P{}.*field, spec);
    complete_param(spec);
    const std::string name = spec.name;
    specs_.push_back(spec);
    fills_.push_back([field, name](const ParamValues& v, P& p) { p.*field = value_of<F>(v, name); });
    if (spec.has_range()) {
      checks_.push_back([field, spec](const std::string& op, const P& p) {
        if constexpr (std::is_arithmetic_v<F>) {
          check_param_range(op, spec, double(p.*field));
        } else if constexpr (std::is_same_v<F, Vec3>) {
          for (int i = 0; i < 3; ++i) check_param_range(op, spec, (p.*field)[i]);
        }
      });
    }
    return std::move(*this);
  }
  // A Choice parameter filling an enum field: each choice's text and its value.
  template <class E>
  ParamSet&& add(E P::*field, ParamSpec spec, std::vector<std::pair<std::string, E>> values) && {
    spec.choices.clear();
    for (const auto& [t, e] : values) {
      spec.choices.push_back(t);
      if (e == P{}.*field) spec.default_value = t;
    }
    complete_param(spec);
    const std::string name = spec.name;
    specs_.push_back(spec);
    fills_.push_back([field, name, values](const ParamValues& v, P& p) {
      const std::string& t = v.get_string(name);
      for (const auto& [c, e] : values)
        if (c == t) p.*field = e;
    });
    return std::move(*this);
  }
  // The parameters of a nested options struct.
  template <class Q>
  ParamSet&& add(Q P::*field, const ParamSet<Q>& part) && {
    for (const ParamSpec& s : part.specs()) specs_.push_back(s);
    fills_.push_back([field, &part](const ParamValues& v, P& p) { part.fill(v, p.*field); });
    checks_.push_back([field, &part](const std::string& op, const P& p) { part.check(op, p.*field); });
    return std::move(*this);
  }

  const std::vector<ParamSpec>& specs() const { return specs_; }
  // Every field from parsed values (fields without a parameter keep P{}'s value).
  P read(const ParamValues& v) const {
    P p{};
    fill(v, p);
    return p;
  }
  void fill(const ParamValues& v, P& p) const {
    for (const auto& f : fills_) f(v, p);
  }
  // Refuses a field outside its declared range (for options built in C++, not parsed).
  void check(const std::string& op, const P& p) const {
    for (const auto& c : checks_) c(op, p);
  }

 private:
  template <class F>
  static std::string default_text(const F& v, const ParamSpec& spec) {
    if constexpr (std::is_same_v<F, bool>) {
      return v ? "true" : "false";
    } else if constexpr (std::is_integral_v<F>) {
      return std::to_string(v);
    } else if constexpr (std::is_floating_point_v<F>) {
      return number_text(double(v));
    } else if constexpr (std::is_same_v<F, Vec3>) {
      if (spec.scalar_ok && v[0] == v[1] && v[1] == v[2]) return number_text(v[0]);
      return number_text(v[0]) + ";" + number_text(v[1]) + ";" + number_text(v[2]);
    } else {
      static_assert(std::is_same_v<F, std::string>, "a parameter field is a number, bool, Vec3 or string");
      return v;
    }
  }
  template <class F>
  static F value_of(const ParamValues& v, const std::string& name) {
    if constexpr (std::is_same_v<F, bool>) {
      return v.get_bool(name);
    } else if constexpr (std::is_integral_v<F>) {
      return F(v.get_int(name));
    } else if constexpr (std::is_floating_point_v<F>) {
      return F(v.get_double(name));
    } else if constexpr (std::is_same_v<F, Vec3>) {
      return v.get_vec3(name);
    } else {
      return v.get_string(name);
    }
  }

  std::vector<ParamSpec> specs_;
  std::vector<std::function<void(const ParamValues&, P&)>> fills_;
  std::vector<std::function<void(const std::string&, const P&)>> checks_;
};

// Parameter lists joined in order (an operator's element parameters, then its options).
std::vector<ParamSpec> joined(std::vector<ParamSpec> a, const std::vector<ParamSpec>& b);

}  // namespace topmod
