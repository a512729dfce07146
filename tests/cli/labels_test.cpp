// The labels menus, panels and Tool by Name show: one for every operator of the full
// table, the original modeler's menu text where it had one, unique; the Remeshing menu's
// submenus from the registry's groups; File > New offering each primitive once.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "app/operator_table.h"

namespace topmod::testing {
namespace {

// Written by hand: a new, renamed or relabelled operator must be added here on purpose.
const std::map<std::string, std::string>& expected_labels() {
  static const std::map<std::string, std::string> labels = {
      {"create-vertex", "Create Vertex"},
      {"delete-vertex", "Delete Vertex"},
      {"insert-edge", "Insert Edge"},
      {"delete-edge", "Delete Edge"},
      {"point-sphere", "Point Sphere"},
      {"tetrahedron", "Tetrahedron"},
      {"cube", "Cube"},
      {"octahedron", "Octahedron"},
      {"dodecahedron", "Dodecahedron"},
      {"icosahedron", "Icosahedron"},
      {"soccer-ball", "Soccer Ball"},
      {"spherical-cube", "Spherical Cube"},
      {"geodesic-dome", "Geodesic Dome"},
      {"buckminsterfullerene", "Buckminsterfullerene"},
      {"torus", "Plain Torus"},
      {"collapse-edge", "Collapse Edge"},
      {"subdivide-edge", "Subdivide Edge"},
      {"splice-corners", "Splice Corners"},
      {"connect-edges", "Connect Edges"},
      {"cleanup-2gons", "Cleanup 2-gons"},
      {"remove-valence2-vertices", "Remove Valence-2 Vertices"},
      {"split-valence2-vertices", "Split Valence-2 Vertices"},
      {"subdivide-face", "Subdivide Face"},
      {"triangulate-face", "Triangulate Face"},
      {"reorder-face", "Reorder Face"},
      {"reverse-orientation", "Reverse Orientation"},
      {"planarize", "Planarize All Faces"},
      {"spheralize", "Make Object Spherical"},
      {"smooth", "Make Object Smooth"},
      {"transform", "Transform"},
      {"extrude-cubical", "Cubical Extrusion"},
      {"extrude-doo-sabin", "Doo-Sabin Extrusion"},
      {"extrude-octahedral", "Octahedral Extrusion"},
      {"stellate-face", "Stellate Face"},
      {"double-stellate-face", "Double Stellate Face"},
      {"extrude-dodecahedral", "Dodecahedral Extrusion"},
      {"extrude-icosahedral", "Icosahedral Extrusion"},
      {"extrude-dome", "Dome Extrusion"},
      {"cut-edges", "Cut by Edge"},
      {"cut-vertices", "Cut by Vertex"},
      {"cut-faces", "Cut by Face"},
      {"convex-hull", "Convex Hull"},
      {"dual-convex-hull", "Dual Convex Hull"},
      {"dual", "Dual"},
      {"root3", "Root-3"},
      {"triangulate", "Triangulate"},
      {"dual-vertex-truncation", "Dual Vertex Truncation"},
      {"stellate", "Stellate"},
      {"honeycomb", "Honeycomb"},
      {"vertex-truncation", "Vertex Truncation"},
      {"linear-vertex-insertion", "Linear Vertex Insertion"},
      {"catmull-clark", "Catmull-Clark"},
      {"doo-sabin", "Doo-Sabin"},
      {"loop", "Loop Subdivision"},
      {"sqrt3", "\u221a3"},
      {"corner-cutting", "Corner Cutting"},
      {"modified-corner-cutting", "Modified Corner Cutting"},
      {"simplest", "Simplest"},
      {"doo-sabin-bc", "Doo-Sabin BC"},
      {"doo-sabin-bc-new", "Doo-Sabin BC New"},
      {"dome", "Dome"},
      {"double-stellate", "Double Stellate"},
      {"1264", "12.6.4"},
      {"dual-1264", "Dual 12.6.4"},
      {"stellate-edge-removal", "Stellate with Edge Removal"},
      {"pentagonalization", "Pentagonalization"},
      {"cubic-pentagonalization", "Cubic Pentagonalization"},
      {"dual-pentagonalization", "Dual Pentagonalization"},
      {"loop-style", "Loop Style Remeshing"},
      {"dual-loop-style", "Dual Loop Style Remeshing"},
      {"dual-loop", "Dual Loop Subdivision"},
      {"dual-hexagon-preserving", "Dual Hexagon Preserving"},
      {"checkerboard", "Checkerboard"},
      {"dual-checkerboard", "Dual Checkerboard"},
      {"pentagon-preserving", "Pentagon Preserving"},
      {"dual-pentagon-preserving", "Dual Pentagon Preserving"},
      {"double-stellate-misc", "Double Stellate (Modified)"},
      {"fractal", "Fractal"},
      {"create-torus", "Create Torus"},
      {"add-handle", "Add Handle (Straight)"},
      {"add-handle-closest", "Add Handle (Closest Corners)"},
      {"add-handle-hermite", "Add Handle (Hermite Curve)"},
      {"add-handle-bezier", "Add Handle (Bezier Curves)"},
      {"rind-scaling", "Rind Modeling (Scaling)"},
      {"rind-thickness", "Rind Modeling (Thickness)"},
      {"wireframe", "Wireframe Modeling"},
      {"wireframe2", "Wireframe Modeling 2"},
      {"columns", "Column Modeling"},
      {"sierpinski", "Sierpinski Tetrahedra"},
      {"menger-sponge", "Menger Sponge"},
      {"multi-face-handle", "Multi-face Handle"},
      {"tile-texture", "Tile Texturing"},
      {"random-texture-coordinates", "Random Texture Coordinates"},
  };
  return labels;
}

TEST(OperatorLabels, EveryOperatorHasTheLabelOfTheTable) {
  const Registry& reg = operator_registry();
  std::set<std::string> seen;
  for (const OperatorSpec& s : reg.all()) {
    SCOPED_TRACE(s.name);
    auto it = expected_labels().find(s.name);
    ASSERT_NE(it, expected_labels().end()) << "operator without a label in the table";
    EXPECT_EQ(s.label, it->second);
    seen.insert(s.name);
  }
  // And no entry of the table names an operator that is gone.
  for (const auto& [name, label] : expected_labels()) EXPECT_TRUE(seen.count(name)) << name << " is not registered";
}

TEST(OperatorLabels, LabelsAreUniqueAndNeverANameOfAnotherOperator) {
  const Registry& reg = operator_registry();
  std::map<std::string, std::string> by_label;  // lowercased label -> operator
  for (const OperatorSpec& s : reg.all()) {
    std::string lower = s.label;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_FALSE(s.label.empty()) << s.name;
    // Tool by Name matches labels without regard to case.
    auto [it, fresh] = by_label.emplace(lower, s.name);
    EXPECT_TRUE(fresh) << s.name << " and " << it->second << " share the label '" << s.label << "'";
    // A label that is another operator's CLI name would make Tool by Name ambiguous.
    const OperatorSpec* other = reg.find(lower);
    EXPECT_TRUE(other == nullptr || other == &s) << s.name << "'s label names " << other->name;
  }
}

TEST(OperatorLabels, RemeshingGroupsAreSubmenusOfAtLeastTwoItems) {
  const Registry& reg = operator_registry();
  std::map<std::string, std::vector<std::string>> groups;
  for (const OperatorSpec& s : reg.all()) {
    if (s.category != "Remeshing") continue;
    // Remeshing / group / label: two levels, every scheme inside a group.
    EXPECT_FALSE(s.group.empty()) << s.name;
    EXPECT_EQ(s.group.find('/'), std::string::npos) << s.name;
    groups[s.group].push_back(s.name);
  }
  const std::set<std::string> want = {"Subdivision", "Triangles", "Quads", "Pentagons", "Hexagons", "Duals", "Other"};
  std::set<std::string> got;
  for (const auto& [g, members] : groups) {
    got.insert(g);
    EXPECT_GE(members.size(), 2u) << "a one-item submenu: " << g;
  }
  EXPECT_EQ(got, want);
  // The subdivision schemes a user looks for first lead their submenu, in this order.
  const std::vector<std::string> leading = {"catmull-clark", "doo-sabin", "loop", "sqrt3"};
  ASSERT_GE(groups["Subdivision"].size(), leading.size());
  EXPECT_EQ(std::vector<std::string>(groups["Subdivision"].begin(), groups["Subdivision"].begin() + 4), leading);
}

TEST(OperatorLabels, FileNewOffersEachPrimitiveOnce) {
  const Registry& reg = operator_registry();
  std::set<std::string> offered;
  for (const OperatorSpec& s : reg.all()) {
    if (!s.creates_mesh || s.menu_twin) continue;
    EXPECT_TRUE(offered.insert(s.label).second) << s.label;
  }
  // The two tori are one entry, create-torus's; both names still run.
  EXPECT_TRUE(offered.count("Create Torus"));
  ASSERT_NE(reg.find("torus"), nullptr);
  ASSERT_NE(reg.find("create-torus"), nullptr);
  EXPECT_TRUE(reg.find("torus")->menu_twin);
  EXPECT_FALSE(reg.find("create-torus")->menu_twin);
  EXPECT_TRUE(reg.find("create-torus")->creates_mesh);
  // Every other primitive is offered: the menu loses nothing but the duplicate.
  size_t primitives = 0;
  for (const OperatorSpec& s : reg.all()) primitives += s.creates_mesh ? 1 : 0;
  EXPECT_EQ(offered.size(), primitives - 1);
}

}  // namespace
}  // namespace topmod::testing
