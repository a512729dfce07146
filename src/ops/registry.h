#pragma once
// One registry describes every user-visible operation once: its kebab-case name
// (docs/operators.md), category, parameters (type, default, range, description) and
// how to run it. topmod-cli, the GUI's menus and tool panels, and the undo labels
// are all generated from it.
//
// Each operator family provides `void register_<family>_operators(Registry&)`; the
// application layer (src/app) calls them all to assemble the full table.
#include <functional>
#include <map>
#include <string>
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

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::string description;           // one line, shown by --list-ops and as a GUI tooltip
  std::string default_value;         // as text; empty + required => must be given
  double min = -1e300, max = 1e300;  // Int and Double ranges (inclusive)
  std::vector<std::string> choices;  // for Choice
  std::string face_key;              // for Corner: the key holding the face number
  bool required = false;             // element parameters usually are
  bool scalar_ok = false;            // Vec3 accepts a single number
};

// Short constructors for the registration tables of every operator family.
struct ParamSpec;
ParamSpec param(const std::string& name, ParamType type, const std::string& description,
                const std::string& default_value = "", bool required = false);
// An Int, Double or Vec3 parameter with its inclusive range.
ParamSpec ranged(const std::string& name, ParamType type, const std::string& description,
                 const std::string& default_value, double min, double max);
// A required corner picked as `face_key`=face, `name`=corner.
ParamSpec corner_param(const std::string& name, const std::string& face_key, const std::string& description);
// The same with the type in the name, for the registration tables.
ParamSpec double_param(const std::string& name, const std::string& description, const std::string& default_value,
                       double min, double max);
ParamSpec int_param(const std::string& name, const std::string& description, const std::string& default_value,
                    double min, double max);
ParamSpec bool_param(const std::string& name, const std::string& description, const std::string& default_value);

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

// Progress and cancellation for long operations.
struct OperatorContext {
  // Called with a fraction in [0,1]; returning false cancels (the operator throws Cancelled).
  std::function<bool(double)> progress;
  // Convenience for operators: reports progress and throws Cancelled when asked to stop.
  void report(double fraction) const {
    if (progress && !progress(fraction)) throw Cancelled();
  }
};

// What an operator made, so the GUI can select it and the CLI can print it.
struct OperatorResult {
  std::string message;
  std::vector<FaceId> faces;
  std::vector<EdgeId> edges;
  std::vector<VertexId> vertices;
  std::vector<CornerId> corners;
};

// What an operator does to the mesh. Throws InvalidInput (or PreconditionError) to refuse;
// the caller restores the mesh then (see run_operator).
using OperatorRun = std::function<OperatorResult(Mesh&, const ParamValues&, const OperatorContext&)>;

struct OperatorSpec {
  std::string name;      // kebab-case, as in docs/operators.md
  std::string category;  // "Core", "Primitives", "Basics", "Extrusion", "Conical", "Remeshing", "High genus", "Texture"
  std::string group;     // a submenu inside the category (remeshing catalogue groups), may be empty
  std::string description;  // one line
  std::vector<ParamSpec> params;
  OperatorRun run;                   // runs on the mesh
  bool creates_mesh = false;         // primitives: the mesh is replaced, not modified
  std::vector<std::string> aliases;  // other names it answers to
};

// A spec from the fields every operator has; group, aliases and creates_mesh keep their
// defaults for the caller to set.
OperatorSpec operator_spec(std::string category, std::string name, std::string description,
                           std::vector<ParamSpec> params, OperatorRun run);

class Registry {
 public:
  // Adds an operator; a name or alias already present is a logic error (throws).
  void add(OperatorSpec spec);
  const OperatorSpec* find(const std::string& name) const;
  const std::vector<OperatorSpec>& all() const { return specs_; }

 private:
  std::vector<OperatorSpec> specs_;
  std::map<std::string, size_t> index_;
};

// Turns "k=v" texts into checked values: unknown keys, wrong types, values out of range
// and elements that do not exist are refused with an InvalidInput naming the operator,
// the parameter and what it accepts. Defaults fill what is not given.
ParamValues parse_params(const OperatorSpec& spec, const Mesh& mesh, const std::map<std::string, std::string>& raw);

// Splits "name:k=v,k=v" (the CLI's --op argument) into the name and its key/value texts.
std::pair<std::string, std::map<std::string, std::string>> split_op_argument(const std::string& arg);

// Runs an operator as a transaction: on any exception the mesh is restored exactly
// (byte for byte) and the exception propagates.
OperatorResult run_operator(const OperatorSpec& spec, Mesh& mesh, const ParamValues& values,
                            const OperatorContext& ctx = {});

// Describes the registry as text (--list-ops) or JSON (--list-ops --json).
std::string describe_registry(const Registry& reg, bool json);

// The core's four operators as registry entries.
void register_core_operators(Registry& reg);

}  // namespace topmod
