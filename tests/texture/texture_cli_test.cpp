// topmod-cli's texturing: the textured OBJ + MTL + atlas of a tile-textured mesh (read
// by assimp, seamless), a .glb the Khronos validator accepts, --texture and
// --synthesize-tiles.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "image/image.h"
#include "io/mesh_io.h"
#include "support/mesh_fixtures.h"
#include "texture/synthesis.h"
#include "texture/tile_texture.h"
#include "texture_test_util.h"

namespace topmod {
namespace {

using namespace testing;
namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string output;
};
CliRun run(const std::string& command) {
  CliRun r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}
std::string q(const std::string& s) { return "'" + s + "'"; }
std::string cli() { return q(TOPMOD_CLI); }
std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::path(TOPMOD_BINARY_DIR) / "texture-cli-test" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The command of the "done when".
TEST(TextureCli, CatmullClarkThenTileTextureWritesATexturedObjMtlAndAtlas) {
  const std::string dir = fresh_dir("done");
  const CliRun r = run(cli() + " " + q(asset("topmod/cube.obj")) +
                       " --op catmull-clark:levels=2 --op tile-texture:n=2 -o " + q(dir + "/out.obj"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string obj = read_file(dir + "/out.obj"), mtl = read_file(dir + "/out.mtl");
  EXPECT_EQ(obj.substr(0, 15), "mtllib out.mtl\n");
  EXPECT_TRUE(has(obj, "\nusemtl default\n"));
  EXPECT_TRUE(has(mtl, "map_Kd out_atlas.png\n")) << mtl;
  const RgbaImage atlas = read_image(dir + "/out_atlas.png");
  EXPECT_EQ(atlas.width, 4 * 128);  // n^2 tiles of the automatic 128 texels
  EXPECT_EQ(atlas.height, 4 * 128);

  // The mesh: Catmull-Clark twice of the cube (26/48/24, then 98/192/96), every corner
  // on the atlas grid.
  const ReadResult back = read_mesh(dir + "/out.obj");
  EXPECT_EQ(counts(back.mesh), (Counts{98, 192, 96, 1, 0}));
  ASSERT_TRUE(back.mesh.has_texcoords());
  for (CornerId c : back.mesh.corners()) EXPECT_GE(tile_side_colour(back.mesh, c, 2), 0);

  // assimp loads it, with the texture.
  const std::string assimp = TOPMOD_ASSIMP;
  ASSERT_FALSE(assimp.empty() || has(assimp, "NOTFOUND")) << "assimp (assimp-utils) is missing: run scripts/setup.sh";
  const CliRun a = run(q(assimp) + " info " + q(dir + "/out.obj"));
  ASSERT_EQ(a.status, 0) << a.output;
  EXPECT_TRUE(has(a.output, "\nFaces:              192\n")) << a.output;
  EXPECT_TRUE(has(a.output, "$tex.file")) << a.output;

  // And what was written is seamless: the atlas on both sides of every edge.
  size_t edges = 0;
  double worst = 0;
  const int T = 128;
  for (EdgeId e : back.mesh.edges()) {
    const CornerId s0 = back.mesh.side(e, 0), s1 = back.mesh.side(e, 1);
    const auto t0 = tile_of(back.mesh, back.mesh.face(s0), 2), t1 = tile_of(back.mesh, back.mesh.face(s1), 2);
    for (int k = 0; k <= 2 * (T - 1); ++k) {
      const double t = double(k) / (2 * (T - 1));
      const Vec2 u0 = back.mesh.texcoord(s0) * (1 - t) + back.mesh.texcoord(back.mesh.next(s0)) * t;
      const Vec2 u1 = back.mesh.texcoord(s1) * t + back.mesh.texcoord(back.mesh.next(s1)) * (1 - t);
      const auto c0 = sample_tile(atlas, 2, T, t0, u0), c1 = sample_tile(atlas, 2, T, t1, u1);
      for (int ch = 0; ch < 4; ++ch) worst = std::max(worst, std::abs(c0[ch] - c1[ch]));
    }
    ++edges;
  }
  EXPECT_EQ(edges, 192u);
  EXPECT_LE(worst, 1.0);
}

TEST(TextureCli, TiledGlbPassesTheKhronosValidator) {
  const std::string dir = fresh_dir("glb");
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string out = dir + "/tiled" + ext;
    const CliRun r = run(cli() + " " + q(asset("topmod/genus3hexa1.obj")) +
                         " --op catmull-clark --op tile-texture:n=4,seed=3 -o " + q(out));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir + "/tiled_atlas.png"));
    const std::string node = TOPMOD_NODE;
    ASSERT_FALSE(node.empty() || has(node, "NOTFOUND")) << "node is missing: run scripts/setup.sh";
    const CliRun v = run(q(node) + " " + q(TOPMOD_GLTF_VALIDATE_JS) + " " + q(out));
    EXPECT_EQ(v.status, 0) << v.output;
    EXPECT_TRUE(has(v.output, out + ": errors 0 ")) << v.output;
  }
}

TEST(TextureCli, ExplicitTextureIsNamedRelativeToTheOutput) {
  const std::string dir = fresh_dir("explicit");
  fs::create_directories(dir + "/img");
  fs::create_directories(dir + "/sub");
  write_image(dir + "/img/mine.png", procedural_texture(8, 1));
  const CliRun r = run(cli() + " --primitive cube --op random-texture-coordinates --texture " +
                       q(dir + "/img/mine.png") + " -o " + q(dir + "/sub/c.obj"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(read_file(dir + "/sub/c.mtl"), "map_Kd ../img/mine.png\n"));
  EXPECT_FALSE(fs::exists(dir + "/sub/c_texture.png"));  // the given image is used, none made
  // Without --texture, random-texture-coordinates gets the procedural image itself.
  ASSERT_EQ(run(cli() + " --primitive cube --op random-texture-coordinates -o " + q(dir + "/d.obj")).status, 0);
  EXPECT_TRUE(has(read_file(dir + "/d.mtl"), "map_Kd d_texture.png\n"));
  EXPECT_EQ(read_image(dir + "/d_texture.png").width, 256);
  // A mesh with no texturing operator in the run gets no .mtl.
  ASSERT_EQ(run(cli() + " --primitive cube -o " + q(dir + "/plain.obj")).status, 0);
  EXPECT_FALSE(fs::exists(dir + "/plain.mtl"));
}

TEST(TextureCli, AsciiStlFromTheCommandLine) {
  const std::string dir = fresh_dir("stl");
  ASSERT_EQ(run(cli() + " --primitive cube --ascii -o " + q(dir + "/c.stl")).status, 0);
  EXPECT_EQ(read_file(dir + "/c.stl").substr(0, 5), "solid");
  ASSERT_EQ(run(cli() + " --primitive cube -o " + q(dir + "/b.stl")).status, 0);
  EXPECT_EQ(read_file(dir + "/b.stl").size(), 84u + 50u * 12u);
}

TEST(TextureCli, SynthesizeTiles) {
  const std::string dir = fresh_dir("synth");
  write_image(dir + "/in.png", procedural_texture(64, 2));
  CliRun r =
      run(cli() + " --synthesize-tiles " + q(dir + "/in.png:n=4,tile=16,seed=5") + " -o " + q(dir + "/atlas.png"));
  ASSERT_EQ(r.status, 0) << r.output;
  const RgbaImage a = read_image(dir + "/atlas.png");
  EXPECT_EQ(a.width, 16 * 16);
  EXPECT_EQ(a.rgba, synthesize_tiles(read_image(dir + "/in.png"), {.n = 4, .seed = 5, .tile_size = 16}).rgba);
  // Refusals: an odd n (exit 1), a missing image and bad usage (exit 2).
  r = run(cli() + " --synthesize-tiles " + q(dir + "/in.png:n=3") + " -o " + q(dir + "/x.png"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r.output, "n=3 is invalid: expected an even integer in 2..8")) << r.output;
  r = run(cli() + " --synthesize-tiles " + q(dir + "/in.png:n=10") + " -o " + q(dir + "/x.png"));
  EXPECT_EQ(r.status, 1) << r.output;
  r = run(cli() + " --synthesize-tiles " + q(dir + "/none.png") + " -o " + q(dir + "/x.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "none.png")) << r.output;
  r = run(cli() + " --synthesize-tiles " + q(dir + "/in.png") + " -o " + q(dir + "/x.obj"));
  EXPECT_EQ(r.status, 2) << r.output;
  r = run(cli() + " --primitive cube --synthesize-tiles " + q(dir + "/in.png") + " -o " + q(dir + "/x.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/x.png"));
  // tile-texture on a mesh of triangles is refused with the hint.
  r = run(cli() + " --primitive tetrahedron --op tile-texture -o " + q(dir + "/t.obj"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(has(r.output, "catmull-clark")) << r.output;
}

}  // namespace
}  // namespace topmod
