#include "highgenus/register.h"

#include <algorithm>
#include <string>

#include "dlfl/stats.h"
#include "highgenus/detail.h"
#include "highgenus/handles.h"
#include "highgenus/menger.h"
#include "highgenus/multi_face_handle.h"
#include "highgenus/rind.h"
#include "highgenus/sierpinski.h"
#include "highgenus/torus.h"
#include "highgenus/wireframe.h"

namespace topmod {

namespace {

using highgenus_detail::refuse_open_input;

// An entry of the "High genus" category.
OperatorSpec spec(OperatorName name, std::string desc, std::vector<ParamSpec> params, OperatorRun run) {
  return operator_spec("High genus", std::move(name), std::move(desc), std::move(params), std::move(run));
}

// `specs` with `extra` (parameters no struct field holds) placed before the one named
// `before`, where the operator lists them.
std::vector<ParamSpec> inserted_before(std::vector<ParamSpec> specs, const std::string& before,
                                       const std::vector<ParamSpec>& extra) {
  auto at = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& p) { return p.name == before; });
  specs.insert(at, extra.begin(), extra.end());
  return specs;
}

// The two picked corners every corner-matched handle starts from.
std::vector<ParamSpec> handle_corners() {
  return {corner("c1", "f1", "a corner of the first face").with_label("First corner"),
          corner("c2", "f2", "a corner of the second face").with_label("Second corner")};
}

// A handle's faces: the picked corners' faces (or the picked faces) and the degree both
// have once equalised.
uint32_t handle_degree(const Mesh& m, FaceId a, FaceId b) { return std::max(m.degree(a), m.degree(b)); }
uint32_t corner_handle_degree(const Mesh& m, const ParamValues& v) {
  return handle_degree(m, v.get_corner("c1").face, v.get_corner("c2").face);
}

// operators.md 5.2: F += ns - 2 (2ns - 2 triangulated) for s segments between faces of degree n.
double handle_faces(const Mesh& m, uint32_t n, int segments, bool triangulate = false) {
  return double(m.num_faces()) + double(n) * segments * (triangulate ? 2.0 : 1.0) - 2;
}

OperatorResult handle_result(const Mesh& m, const HandleResult& h) {
  OperatorResult r;
  for (const auto& b : h.bands)
    for (FaceId f : b)
      if (m.is_alive(f)) r.faces.push_back(f);
  for (const auto& ring : h.rings) r.vertices.insert(r.vertices.end(), ring.begin(), ring.end());
  r.message = h.joined_components ? "handle joins two components" : "handle added (genus + 1)";
  if (h.scherk_collins_holes) r.message += ", " + std::to_string(h.scherk_collins_holes) + " Scherk-Collins holes";
  return r;
}

OperatorResult genus_message(const Mesh& m, const std::string& what) {
  OperatorResult r;
  r.message = what + ": genus " + std::to_string(genus(m));
  return r;
}

// A tool that takes the whole mesh and its options and is reported by the genus it leaves.
template <class P, class R>
OperatorSpec genus_tool(OperatorName id, std::string desc, const ParamSet<P>& options, R (*tool)(Mesh&, const P&),
                        std::string what, ResultEstimate estimate) {
  OperatorSpec s = spec(id, std::move(desc), options.specs(),
                        [&options, tool, what, name = id.name](Mesh& m, const ParamValues& v, const OperatorContext&) {
                          refuse_open_input(name.c_str(), m);
                          tool(m, options.read(v));
                          return genus_message(m, what);
                        });
  s.estimate_faces = std::move(estimate);
  return s;
}

std::vector<FaceId> punch_list(const Mesh& m, const ParamValues& v) {
  std::vector<FaceId> faces = v.get_faces("faces");
  if (v.given("same-degree-as")) {
    const uint32_t d = m.degree(v.get_face("same-degree-as"));
    for (FaceId f : m.faces())
      if (m.degree(f) == d && std::find(faces.begin(), faces.end(), f) == faces.end()) faces.push_back(f);
  }
  return faces;
}

// operators.md 5.6: a shell of 2F faces, then F + n - 2 per tunnel (cleanup's walls not counted).
double rind_faces(const Mesh& m, const ParamValues& v, double amount) {
  if (amount == 0) return double(m.num_faces());
  double f = 2.0 * double(m.num_faces());
  for (FaceId x : punch_list(m, v)) f += double(m.degree(x)) - 2;
  return f;
}

OperatorResult rind_result(const Mesh& m, const RindResult& r, size_t punched) {
  OperatorResult res;
  if (!r.applied) {
    res.message = "the value 0 leaves the mesh unchanged";
    return res;
  }
  res.faces = r.tunnel_faces;
  res.message = std::to_string(punched) + " tunnel(s), genus " + std::to_string(genus(m));
  return res;
}

size_t non_loop_edges(const Mesh& m) {
  size_t n = 0;
  for (EdgeId e : m.edges())
    if (!m.is_self_loop(e)) ++n;
  return n;
}

}  // namespace

void register_highgenus_operators(Registry& reg) {
  OperatorSpec torus = spec({"create-torus", "Create Torus"},
                            "A torus of S bridged cross-sections, with twists, triangulation or Scherk-Collins holes",
                            create_torus_params().specs(), [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                              auto t = create_torus(create_torus_params().read(v));
                              m = std::move(t.mesh);
                              return genus_message(m, "torus");
                            });
  torus.creates_mesh = true;
  // operators.md 5.1: Sm quads (2Sm triangles), and the Scherk-Collins holes of every band.
  torus.estimate_faces = [](const Mesh&, const ParamValues& v) {
    const CreateTorusParams p = create_torus_params().read(v);
    const double sm = double(p.segments) * p.section_vertices;
    if (!p.scherk_collins) return p.triangulate ? 2 * sm : sm;
    return sm + scherk_collins_faces(p.segments, uint32_t(p.section_vertices), p.scherk);
  };
  reg.add(std::move(torus));

  OperatorSpec linear = spec(
      {"add-handle", "Add Handle (Straight)"},
      "A straight handle between two faces; the picked corners fix the correspondence",
      joined(handle_corners(), handle_params().specs()), [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        return handle_result(
            m, add_handle(m, v.get_corner("c1").corner, v.get_corner("c2").corner, handle_params().read(v)));
      });
  linear.estimate_faces = [](const Mesh& m, const ParamValues& v) {
    return handle_faces(m, corner_handle_degree(m, v), handle_params().read(v).segments);
  };
  reg.add(std::move(linear));

  OperatorSpec closest = spec({"add-handle-closest", "Add Handle (Closest Corners)"},
                              "A straight handle between two faces, matched at their closest corners",
                              joined({face("f1", "the first face").with_label("First face"),
                                      face("f2", "the second face").with_label("Second face")},
                                     closest_handle_params().specs()),
                              [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                                return handle_result(m, add_handle_closest(m, v.get_face("f1"), v.get_face("f2"),
                                                                           closest_handle_params().read(v)));
                              });
  closest.estimate_faces = [](const Mesh& m, const ParamValues& v) {
    return handle_faces(m, handle_degree(m, v.get_face("f1"), v.get_face("f2")),
                        closest_handle_params().read(v).segments);
  };
  reg.add(std::move(closest));

  // bend-direction has no default (the curve finds one), so no field holds it as a parameter.
  const ParamSpec bend_direction =
      vec3("bend-direction", -1e300, 1e300, "faces pointing away from each other: direction to bend toward");
  OperatorSpec hermite = spec(
      {"add-handle-hermite", "Add Handle (Hermite Curve)"},
      "A curved handle along a Hermite curve, the faces' shapes interpolated",
      joined(handle_corners(), inserted_before(hermite_handle_params().specs(), "scherk-collins", {bend_direction})),
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        HermiteHandleParams p = hermite_handle_params().read(v);
        if (v.given("bend-direction")) p.bend_direction = v.get_vec3("bend-direction");
        return handle_result(m, add_handle_hermite(m, v.get_corner("c1").corner, v.get_corner("c2").corner, p));
      });
  hermite.estimate_faces = [](const Mesh& m, const ParamValues& v) {
    const HermiteHandleParams p = hermite_handle_params().read(v);
    const uint32_t n = corner_handle_degree(m, v);
    const double f = handle_faces(m, n, p.segments, p.triangulate);
    return p.scherk_collins ? f + scherk_collins_faces(p.segments, n, p.scherk) : f;
  };
  reg.add(std::move(hermite));

  OperatorSpec bezier =
      spec({"add-handle-bezier", "Add Handle (Bezier Curves)"},
           "A curved handle where every vertex pair follows its own cubic curve (equal degrees)",
           joined(handle_corners(), bezier_handle_params().specs()),
           [](Mesh& m, const ParamValues& v, const OperatorContext&) {
             return handle_result(m, add_handle_bezier(m, v.get_corner("c1").corner, v.get_corner("c2").corner,
                                                       bezier_handle_params().read(v)));
           });
  bezier.estimate_faces = [](const Mesh& m, const ParamValues& v) {
    return handle_faces(m, corner_handle_degree(m, v), bezier_handle_params().read(v).segments);
  };
  reg.add(std::move(bezier));

  // The two rinds differ in their options (the amount first, cleanup last); the faces to
  // punch go between.
  auto add_rind = [&]<class P>(OperatorName id, std::string desc, const ParamSet<P>& options,
                               RindResult (*rind)(Mesh&, const std::vector<FaceId>&, const P&), double P::*amount) {
    const std::vector<ParamSpec> punch = {
        faces("faces", "faces to punch through the rind").optional(),
        face("same-degree-as", "also punch every face of this face's degree").optional()};
    OperatorSpec s = spec(id, std::move(desc), inserted_before(options.specs(), "cleanup", punch),
                          [&options, rind, name = id.name](Mesh& m, const ParamValues& v, const OperatorContext&) {
                            refuse_open_input(name.c_str(), m);
                            const std::vector<FaceId> faces = punch_list(m, v);
                            const RindResult r = rind(m, faces, options.read(v));
                            return rind_result(m, r, faces.size());
                          });
    s.estimate_faces = [&options, amount](const Mesh& m, const ParamValues& v) {
      return rind_faces(m, v, options.read(v).*amount);
    };
    reg.add(std::move(s));
  };
  add_rind({"rind-scaling", "Rind Modeling (Scaling)"},
           "An inner (or outer) scaled copy as a rind, punched through at the given faces", rind_scaling_params(),
           &rind_scaling, &RindScalingParams::scale);
  add_rind({"rind-thickness", "Rind Modeling (Thickness)"},
           "A rind of uniform thickness along the vertex normals, punched through at the given faces",
           rind_thickness_params(), &rind_thickness, &RindThicknessParams::thickness);

  // operators.md 5.7, 5.8: 4E beam quads and two faces per old vertex.
  auto wireframe_faces = [](const Mesh& m, const ParamValues&) {
    return 4.0 * double(m.num_edges()) + 2.0 * double(m.num_vertices());
  };
  reg.add(genus_tool({"wireframe", "Wireframe Modeling"}, "Every edge a beam, every face an opening",
                     wireframe_params(), &wireframe, "wireframe", wireframe_faces));
  reg.add(genus_tool({"wireframe2", "Wireframe Modeling 2"}, "Wireframe with beam depth and width set apart",
                     wireframe2_params(), &wireframe2, "wireframe2", wireframe_faces));
  // operators.md 5.9 gives 8E + 2V for m = 4: mE bridge quads, 2V caps, and a strip between
  // each pair of neighbouring rings at a node (2E pairs), joining half-rings of floor(m/2)
  // and ceil(m/2) sides: m/2 quads for an even m, else m - 1 faces.
  reg.add(genus_tool({"columns", "Column Modeling"}, "Round struts along the edges joined at the vertices",
                     columns_params(), &columns, "columns", [](const Mesh& m, const ParamValues& v) {
                       const int s = columns_params().read(v).segments;
                       const double strip = s % 2 ? s - 1 : s / 2;
                       return (s + 2 * strip) * double(m.num_edges()) + 2.0 * double(m.num_vertices());
                     }));

  OperatorSpec sierp = spec({"sierpinski", "Sierpinski Tetrahedra"},
                            "Sierpinski construction: every vertex a corner pyramid touching its neighbours",
                            sierpinski_params().specs(), [](Mesh& m, const ParamValues& v, const OperatorContext& ctx) {
                              refuse_open_input("sierpinski", m);
                              // One level at a time, so that progress can be told between them.
                              const int levels = sierpinski_params().read(v).levels;
                              for (int i = 0; i < levels; ++i) {
                                ctx.report(double(i) / double(levels));
                                sierpinski(m, SierpinskiParams{});
                              }
                              return genus_message(m, "sierpinski");
                            });
  // operators.md 5.10 level by level, E_s the edges that are not self-loops: V' = V + E_s,
  // E' = E + 4E_s (4E_s of them not loops) and genus E_s - V + 1 give F' = V + E + E_s
  // (V + 2E on a mesh without self-loops).
  sierp.estimate_faces = [](const Mesh& m, const ParamValues& v) {
    double nv = double(m.num_vertices()), ne = double(m.num_edges()), ns = double(non_loop_edges(m));
    double nf = double(m.num_faces());
    for (int i = 0; i < sierpinski_params().read(v).levels; ++i) {
      nf = nv + ne + ns;
      nv += ns;
      ne += 4 * ns;
      ns *= 4;
    }
    return nf;
  };
  reg.add(std::move(sierp));

  // operators.md 5.12 without collapses: F' = V + 7E (each collapse can only lower it).
  reg.add(genus_tool(
      {"menger-sponge", "Menger Sponge"}, "Menger-like sponge: a tunnel through every face into an inner shell",
      menger_params(), &menger_sponge, "menger sponge",
      [](const Mesh& m, const ParamValues&) { return double(m.num_vertices()) + 7.0 * double(m.num_edges()); }));

  reg.add(spec(
      {"multi-face-handle", "Multi-face Handle"},
      "One junction joining three or more faces: a convex hull bridged to each, or quads between their closest edges",
      joined({faces("faces", "the faces to join (at least 3)")}, multi_face_handle_params().specs()),
      [](Mesh& m, const ParamValues& v, const OperatorContext& ctx) {
        const MultiFaceHandleResult r =
            multi_face_handle(m, v.get_faces("faces"), multi_face_handle_params().read(v), ctx);
        OperatorResult res = genus_message(m, "multi-face handle");
        res.message += ", " + std::to_string(r.connections) + " connection(s)";
        if (!r.unpaired.empty())
          res.message += ", " + std::to_string(r.unpaired.size()) + " face(s) with no hull face opposite";
        res.faces = r.faces;
        res.edges = r.edges;
        return res;
      }));
}

}  // namespace topmod
