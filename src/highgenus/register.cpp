#include "highgenus/register.h"

#include <algorithm>
#include <string>

#include "dlfl/stats.h"
#include "highgenus/handles.h"
#include "highgenus/menger.h"
#include "highgenus/multi_face_handle.h"
#include "highgenus/rind.h"
#include "highgenus/sierpinski.h"
#include "highgenus/torus.h"
#include "highgenus/wireframe.h"

namespace topmod {

namespace {

// An entry of the "High genus" category.
OperatorSpec spec(std::string name, std::string desc, std::vector<ParamSpec> params, OperatorRun run) {
  return operator_spec("High genus", std::move(name), std::move(desc), std::move(params), std::move(run));
}

// The two picked corners every corner-matched handle starts from.
std::vector<ParamSpec> handle_corners() {
  return {corner_param("c1", "f1", "a corner of the first face"),
          corner_param("c2", "f2", "a corner of the second face")};
}

std::vector<ParamSpec> scherk_params() {
  return {bool_param("scherk-collins", "Scherk-Collins holes across every band (needs an even ring size)", "false"),
          double_param("sc-pinch", "Scherk-Collins: pinch of the hole handles", "1", -1, 10),
          double_param("sc-pinch-center", "Scherk-Collins: pinch centre", "0.5", 0.1, 1),
          double_param("sc-pinch-width", "Scherk-Collins: pinch width (exponent)", "1", 0.001, 10),
          int_param("sc-segments", "Scherk-Collins: segments of each hole handle", "2", 1, 100),
          int_param("sc-init-skip", "Scherk-Collins: first quad paired", "1", 0, 100),
          int_param("sc-skip", "Scherk-Collins: quads skipped between holes", "0", 0, 100),
          int_param("sc-hole-twist", "Scherk-Collins: twist added from band to band", "1", 0, 100),
          int_param("sc-segment-skip", "Scherk-Collins: bands skipped between holed bands", "0", 0, 100)};
}
ScherkCollinsParams scherk_values(const ParamValues& v) {
  ScherkCollinsParams s;
  s.pinch = v.get_double("sc-pinch");
  s.pinch_center = v.get_double("sc-pinch-center");
  s.pinch_width = v.get_double("sc-pinch-width");
  s.hole_segments = int(v.get_int("sc-segments"));
  s.init_skip = int(v.get_int("sc-init-skip"));
  s.skip = int(v.get_int("sc-skip"));
  s.hole_twist = int(v.get_int("sc-hole-twist"));
  s.segment_skip = int(v.get_int("sc-segment-skip"));
  return s;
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

std::vector<FaceId> punch_list(const Mesh& m, const ParamValues& v) {
  std::vector<FaceId> faces = v.get_faces("faces");
  if (v.given("same-degree-as")) {
    const uint32_t d = m.degree(v.get_face("same-degree-as"));
    for (FaceId f : m.faces())
      if (m.degree(f) == d && std::find(faces.begin(), faces.end(), f) == faces.end()) faces.push_back(f);
  }
  return faces;
}

}  // namespace

void register_highgenus_operators(Registry& reg) {
  OperatorSpec torus =
      spec("create-torus", "A torus of S bridged cross-sections, with twists, triangulation or Scherk-Collins holes",
           joined({int_param("segments", "cross-sections round the core circle", "8", 3, 100),
                   double_param("radius", "radius of the core circle", "4", 0.01, 10),
                   int_param("section-vertices", "vertices of each cross-section", "8", 3, 64),
                   double_param("section-radius", "radius of the cross-section", "2", 0.1, 5),
                   double_param("rotation", "rotation of the cross-section (degrees)", "0", 0, 360),
                   int_param("twists", "full twists", "0", 0, 10),
                   int_param("partial-twists", "partial twists in steps of 1/m turn (0..m-1)", "0", 0, 63),
                   bool_param("triangulate", "split every quad into two triangles", "false")},
                  scherk_params()),
           [](Mesh& m, const ParamValues& v, const OperatorContext&) {
             CreateTorusParams p;
             p.segments = int(v.get_int("segments"));
             p.radius = v.get_double("radius");
             p.section_vertices = int(v.get_int("section-vertices"));
             p.section_radius = v.get_double("section-radius");
             p.rotation_degrees = v.get_double("rotation");
             p.twists = int(v.get_int("twists"));
             p.partial_twists = int(v.get_int("partial-twists"));
             p.triangulate = v.get_bool("triangulate");
             p.scherk_collins = v.get_bool("scherk-collins");
             p.scherk = scherk_values(v);
             auto t = create_torus(p);
             m = std::move(t.mesh);
             return genus_message(m, "torus");
           });
  torus.creates_mesh = true;
  reg.add(std::move(torus));

  const ParamSpec segments = int_param("segments", "bands of the handle", "10", 1, 100);
  const ParamSpec pinch = double_param("pinch", "scale of the ring at the pinch centre", "1", -1, 10);
  const ParamSpec weight1 = double_param("weight1", "tangent length at the first face", "25", -100, 100);
  reg.add(
      spec("add-handle", "A straight handle between two faces; the picked corners fix the correspondence",
           joined(handle_corners(),
                  {segments, pinch, double_param("pinch-center", "where along the handle the pinch is", "0.5", 0.1, 1),
                   double_param("pinch-width", "exponent of the pinch profile", "1", 0.001, 10)}),
           [](Mesh& m, const ParamValues& v, const OperatorContext&) {
             HandleParams p;
             p.segments = int(v.get_int("segments"));
             p.pinch = v.get_double("pinch");
             p.pinch_center = v.get_double("pinch-center");
             p.pinch_width = v.get_double("pinch-width");
             return handle_result(m, add_handle(m, v.get_corner("c1").corner, v.get_corner("c2").corner, p));
           }));
  reg.add(spec("add-handle-closest", "A straight handle between two faces, matched at their closest corners",
               {param("f1", ParamType::Face, "the first face", "", true),
                param("f2", ParamType::Face, "the second face", "", true), segments},
               [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                 ClosestHandleParams p;
                 p.segments = int(v.get_int("segments"));
                 return handle_result(m, add_handle_closest(m, v.get_face("f1"), v.get_face("f2"), p));
               }));
  reg.add(spec(
      "add-handle-hermite", "A curved handle along a Hermite curve, the faces' shapes interpolated",
      joined(
          joined(handle_corners(),
                 {segments, weight1,
                  double_param("weight2", "tangent length at the second face (when not symmetric)", "25", -100, 100),
                  bool_param("symmetric", "use weight1 at both ends", "true"),
                  int_param("extra-twists", "full turns of the correspondence", "0", 0, 100), pinch,
                  double_param("pinch-center", "where along the handle the pinch is", "0.5", 0.001, 0.999),
                  double_param("bubble", "exponent of the pinch profile", "1", 0.001, 10),
                  bool_param("triangulate", "triangulate the bands", "false"),
                  double_param("normal-twist", "turns the end directions toward or away from each other", "0", -1, 1),
                  double_param("bend-angle", "faces pointing away from each other: angle the ends bend by (degrees)",
                               "60", 0.001, 89.999),
                  param("bend-direction", ParamType::Vec3,
                        "faces pointing away from each other: direction to bend toward")}),
          scherk_params()),
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        HermiteHandleParams p;
        p.segments = int(v.get_int("segments"));
        p.weight1 = v.get_double("weight1");
        p.weight2 = v.get_double("weight2");
        p.symmetric = v.get_bool("symmetric");
        p.extra_twists = int(v.get_int("extra-twists"));
        p.pinch = v.get_double("pinch");
        p.pinch_center = v.get_double("pinch-center");
        p.bubble = v.get_double("bubble");
        p.triangulate = v.get_bool("triangulate");
        p.normal_twist = v.get_double("normal-twist");
        p.bend_angle = v.get_double("bend-angle");
        if (v.given("bend-direction")) p.bend_direction = v.get_vec3("bend-direction");
        p.scherk_collins = v.get_bool("scherk-collins");
        p.scherk = scherk_values(v);
        return handle_result(m, add_handle_hermite(m, v.get_corner("c1").corner, v.get_corner("c2").corner, p));
      }));
  reg.add(
      spec("add-handle-bezier", "A curved handle where every vertex pair follows its own cubic curve (equal degrees)",
           joined(handle_corners(),
                  {segments, weight1, double_param("weight2", "tangent length at the second face", "25", -100, 100)}),
           [](Mesh& m, const ParamValues& v, const OperatorContext&) {
             BezierHandleParams p;
             p.segments = int(v.get_int("segments"));
             p.weight1 = v.get_double("weight1");
             p.weight2 = v.get_double("weight2");
             return handle_result(m, add_handle_bezier(m, v.get_corner("c1").corner, v.get_corner("c2").corner, p));
           }));

  // The two rinds differ in their amount parameter (and which operator it feeds).
  auto rind_spec = [&](std::string name, std::string desc, ParamSpec amount, bool scaling) {
    reg.add(spec(std::move(name), std::move(desc),
                 {amount, param("faces", ParamType::Faces, "faces to punch through the rind"),
                  param("same-degree-as", ParamType::Face, "also punch every face of this face's degree"),
                  bool_param("cleanup", "remove the walls between tunnels through adjacent faces", "true")},
                 [scaling](Mesh& m, const ParamValues& v, const OperatorContext&) {
                   const std::vector<FaceId> faces = punch_list(m, v);
                   RindResult r;
                   if (scaling) {
                     RindScalingParams p;
                     p.scale = v.get_double("scale");
                     p.cleanup = v.get_bool("cleanup");
                     r = rind_scaling(m, faces, p);
                   } else {
                     RindThicknessParams p;
                     p.thickness = v.get_double("thickness");
                     p.cleanup = v.get_bool("cleanup");
                     r = rind_thickness(m, faces, p);
                   }
                   OperatorResult res;
                   if (!r.applied) {
                     res.message = "the value 0 leaves the mesh unchanged";
                     return res;
                   }
                   res.faces = r.tunnel_faces;
                   res.message = std::to_string(faces.size()) + " tunnel(s), genus " + std::to_string(genus(m));
                   return res;
                 }));
  };
  rind_spec("rind-scaling", "An inner (or outer) scaled copy as a rind, punched through at the given faces",
            double_param("scale", "scale of the copy (< 0: the original grows by -1/s); 0 does nothing", "0.9", -1, 1),
            true);
  rind_spec("rind-thickness",
            "A rind of uniform thickness along the vertex normals, punched through at the given faces",
            double_param("thickness", "thickness (> 0 inside, < 0 outside); 0 does nothing", "0.5", -1, 1), false);

  const ParamSpec split_valence2 =
      bool_param("split-valence2", "split valence-2 vertices of the face-copy mesh", "true");
  reg.add(spec("wireframe", "Every edge a beam, every face an opening",
               {double_param("thickness", "beam width and depth", "0.25", 0, 1), split_valence2},
               [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                 wireframe(m, {v.get_double("thickness"), v.get_bool("split-valence2")});
                 return genus_message(m, "wireframe");
               }));
  reg.add(spec("wireframe2", "Wireframe with beam depth and width set apart",
               {double_param("thickness", "beam depth", "0.25", 0, 1),
                double_param("width", "beam width", "0.25", 0, 1), split_valence2},
               [](Mesh& m, const ParamValues& v, const OperatorContext&) {
                 wireframe2(m, {v.get_double("thickness"), v.get_double("width"), v.get_bool("split-valence2")});
                 return genus_message(m, "wireframe2");
               }));
  reg.add(spec(
      "columns", "Round struts along the edges joined at the vertices",
      {double_param("thickness", "strut radius", "0.25", 0, 1), int_param("segments", "sides of a strut", "4", 3, 100)},
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        columns(m, {v.get_double("thickness"), int(v.get_int("segments"))});
        return genus_message(m, "columns");
      }));
  reg.add(spec("sierpinski", "Sierpinski construction: every vertex a corner pyramid touching its neighbours",
               {int_param("levels", "levels to apply", "1", 1, 6)},
               [](Mesh& m, const ParamValues& v, const OperatorContext& ctx) {
                 SierpinskiParams p;
                 for (long i = 0; i < v.get_int("levels"); ++i) {
                   ctx.report(double(i) / double(v.get_int("levels")));
                   sierpinski(m, p);
                 }
                 return genus_message(m, "sierpinski");
               }));
  reg.add(spec(
      "menger-sponge", "Menger-like sponge: a tunnel through every face into an inner shell",
      {double_param("thickness", "inset and depth", "0.67", 0.01, 1),
       double_param("collapse-threshold", "inner edges shorter than this times the thickness collapse", "0", 0, 10),
       bool_param("fractional", "thickness as a fraction of the edge lengths (needed to iterate)", "false")},
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        menger_sponge(m, {v.get_double("thickness"), v.get_double("collapse-threshold"), v.get_bool("fractional")});
        return genus_message(m, "menger sponge");
      }));

  ParamSpec method = param("method", ParamType::Choice,
                           "convex-hull: bridge every face to a hull of their points; closest-edge: join nearest "
                           "facing edges",
                           "convex-hull");
  method.choices = {"convex-hull", "closest-edge"};
  reg.add(spec(
      "multi-face-handle",
      "One junction joining three or more faces: a convex hull bridged to each, or quads between their closest edges",
      {param("faces", ParamType::Faces, "the faces to join (at least 3)", "", true), method,
       double_param("scale", "convex-hull: scale of the hull points about their mean", "1", 0, 5),
       double_param("extrude-distance", "convex-hull: how far each face's points move along its normal", "0.5", -2, 2),
       bool_param("use-max-offsets", "convex-hull: move each face as far as it can go without crossing the others",
                  "false")},
      [](Mesh& m, const ParamValues& v, const OperatorContext&) {
        MultiFaceHandleParams p;
        p.method = v.get_string("method") == "closest-edge" ? MultiFaceHandleMethod::ClosestEdge
                                                            : MultiFaceHandleMethod::ConvexHull;
        p.scale = v.get_double("scale");
        p.extrude_distance = v.get_double("extrude-distance");
        p.use_max_offsets = v.get_bool("use-max-offsets");
        const MultiFaceHandleResult r = multi_face_handle(m, v.get_faces("faces"), p);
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
