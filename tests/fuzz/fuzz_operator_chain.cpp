// libFuzzer target: random chains of registered operators with random parameter text on
// small meshes. After every accepted step the mesh must validate(); a refusal
// (InvalidInput, PreconditionError) must leave it byte for byte as it was. Anything else
// (a crash, a sanitizer report, another exception) is a finding.
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "app/operator_table.h"
#include "dlfl/validate.h"
#include "ops/primitives.h"

namespace {

using namespace topmod;

constexpr size_t kMaxFaces = 4000;  // keeps each input fast: chains stop growing past it

Mesh start_mesh(uint8_t pick) {
  switch (pick % 5) {
    case 0:
      return make_tetrahedron();
    case 1:
      return make_cube();
    case 2:
      return make_octahedron();
    case 3:
      return make_torus();
    default:
      return make_dodecahedron();
  }
}

// A value for one parameter: mostly plausible (inside the soft range, an element that
// exists), sometimes junk, so both the checks and the operators are reached.
std::string value_for(const ParamSpec& p, const Mesh& m, FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange<int>(0, 15) == 0) return in.ConsumeRandomLengthString(12);
  const auto element = [&](size_t count) { return std::to_string(in.ConsumeIntegralInRange<size_t>(0, count)); };
  switch (p.type) {
    case ParamType::Int:
      return std::to_string(long(in.ConsumeIntegralInRange<long>(long(p.soft_min), long(p.soft_max))));
    case ParamType::Double:
      return std::to_string(in.ConsumeFloatingPointInRange<double>(p.soft_min, p.soft_max));
    case ParamType::Bool:
      return in.ConsumeBool() ? "true" : "false";
    case ParamType::Choice:
      return p.choices.empty() ? "" : p.choices[in.ConsumeIntegralInRange<size_t>(0, p.choices.size() - 1)];
    case ParamType::String:
      return in.ConsumeRandomLengthString(8);
    case ParamType::Vec3: {
      const auto c = [&] { return std::to_string(in.ConsumeFloatingPointInRange<double>(-2, 2)); };
      return c() + ";" + c() + ";" + c();
    }
    case ParamType::Face:
      return element(m.num_faces());
    case ParamType::Faces:
      return in.ConsumeBool() ? "all" : element(m.num_faces()) + ";" + element(m.num_faces());
    case ParamType::Edge:
    case ParamType::Edges:
      return element(m.num_edges());
    case ParamType::Vertex:
    case ParamType::Vertices:
      return element(m.num_vertices());
    case ParamType::Corner:
      return element(4);
    case ParamType::Corners:
      return element(m.num_faces()) + "." + element(4);
  }
  return "";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  const Registry& reg = operator_registry();
  Mesh mesh = start_mesh(in.ConsumeIntegral<uint8_t>());
  for (int step = 0; step < 6 && in.remaining_bytes() > 0; ++step) {
    const OperatorSpec& op = reg.all()[in.ConsumeIntegralInRange<size_t>(0, reg.all().size() - 1)];
    std::map<std::string, std::string> raw;
    for (const ParamSpec& p : op.params) {
      if (!p.required && in.ConsumeBool()) continue;
      if (p.type == ParamType::Corner)
        raw[p.face_key] = std::to_string(in.ConsumeIntegralInRange<size_t>(0, mesh.num_faces()));
      raw[p.name] = value_for(p, mesh, in);
    }
    const Mesh before = mesh;
    bool refused = false;
    try {
      const ParamValues values = parse_params(op, mesh, raw);
      if (op.estimate_faces && op.estimate_faces(mesh, values) > double(kMaxFaces)) continue;
      if (!op.estimate_faces && values.given("levels") && values.get_int("levels") > 1) continue;
      run_operator(op, mesh, values);
    } catch (const InvalidInput&) {
      refused = true;
    } catch (const PreconditionError&) {
      refused = true;
    }
    if (refused && !(mesh == before)) {
      std::fprintf(stderr, "fuzz: %s refused but changed the mesh\n", op.name.c_str());
      std::abort();
    }
    if (!refused) {
      const auto report = validate(mesh);
      if (!report.ok()) {
        std::fprintf(stderr, "fuzz: %s left an invalid mesh:\n%s\n", op.name.c_str(), report.text().c_str());
        std::abort();
      }
    }
    if (mesh.num_faces() > kMaxFaces) break;
  }
  return 0;
}
