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
#include "ops/params.h"

namespace topmod {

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

// The number of faces an operator's result will have, estimated from the input and the
// parameters before anything runs (docs/operators.md's count formulas); 0 when there is no
// estimate. Size guards and progress use it.
using ResultEstimate = std::function<double(const Mesh&, const ParamValues&)>;

struct OperatorSpec {
  std::string name;      // kebab-case, as in docs/operators.md
  std::string label;     // what menus and panels show; derived from the name unless set
  std::string category;  // "Core", "Primitives", "Basics", "Extrusion", "Conical", "Remeshing", "High genus", "Texture"
  std::string group;     // a submenu inside the category (remeshing catalogue groups), may be empty
  std::string description;  // one line
  std::vector<ParamSpec> params;
  OperatorRun run;                   // runs on the mesh
  bool creates_mesh = false;         // primitives: the mesh is replaced, not modified
  std::vector<std::string> aliases;  // other names it answers to
  bool menu_twin = false;            // menus leave it out: another entry offers the same (torus: create-torus)
  ResultEstimate estimate_faces;     // may be empty: no estimate

  // The parameter with this key or alias, or null.
  const ParamSpec* find_param(const std::string& key) const;
};

// An operator's CLI name and the label people read, declared together where it is
// registered: {"catmull-clark", "Catmull-Clark"}. A bare name leaves the label to be
// derived from it.
struct OperatorName {
  OperatorName(const char* n) : name(n) {}
  OperatorName(std::string n, std::string l = {}) : name(std::move(n)), label(std::move(l)) {}
  std::string name;
  std::string label;
};

// A spec from the fields every operator has; group, aliases and creates_mesh keep their
// defaults for the caller to set.
OperatorSpec operator_spec(std::string category, OperatorName name, std::string description,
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

// How a front end words a refusal: the CLI names parameters by key (`faces=`), a panel by
// label ("Faces"). A refusal that is not about one parameter reads the same in both.
enum class Wording { Cli, Panel };
std::string word_refusal(const InvalidInput& e, const OperatorSpec* spec, Wording wording);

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
