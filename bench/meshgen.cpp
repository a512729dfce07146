// topmod-meshgen SPEC OUTPUT: writes a benchmark mesh (bench/mesh_generator.h) to a
// file through the project's writers (format by extension: .obj, .off, .dlfl), e.g.
//   topmod-meshgen cube:408 cube408.obj     (998,784 quads, about 50 MB)
#include <cstdio>
#include <exception>

#include "dlfl/builder.h"
#include "io/mesh_io.h"
#include "mesh_generator.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr,
                 "usage: topmod-meshgen SPEC OUTPUT\n"
                 "  SPEC: cube | cube:N (N x N quads a side) | ico | ico:L (L 1-to-4 splits)\n"
                 "  OUTPUT: .obj, .off or .dlfl\n");
    return 2;
  }
  try {
    const topmod::Mesh mesh = topmod::build_polygon_mesh(topmod::bench::generate_mesh(argv[1]));
    for (const std::string& w : topmod::write_mesh(argv[2], mesh))
      std::fprintf(stderr, "topmod-meshgen: warning: %s\n", w.c_str());
    std::printf("%s: %zu vertices, %zu edges, %zu faces\n", argv[2], mesh.num_vertices(), mesh.num_edges(),
                mesh.num_faces());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "topmod-meshgen: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
