// libFuzzer target for one mesh reader, chosen at compile time by TOPMOD_FUZZ_READER
// (obj, off, dlfl, gltf, glb, stl, ply). Any input either reads into a mesh that validate()
// accepts or is refused with the reader's IoError; anything else (a crash, a sanitizer
// report, another exception, an invalid mesh) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "dlfl/validate.h"
#include "io/export.h"
#include "io/mesh_io.h"

namespace {

topmod::ReadResult read(std::string_view bytes) {
  using namespace topmod;
#if TOPMOD_FUZZ_READER_obj
  return read_obj_text(bytes, "fuzz.obj");
#elif TOPMOD_FUZZ_READER_off
  return read_off_text(bytes, "fuzz.off");
#elif TOPMOD_FUZZ_READER_dlfl
  return read_dlfl_text(bytes, "fuzz.dlfl");
#elif TOPMOD_FUZZ_READER_gltf || TOPMOD_FUZZ_READER_glb
  // External buffers and images are looked up in a folder that does not exist.
  return read_gltf_bytes(bytes, "fuzz.gltf", "/nonexistent-fuzz-dir");
#elif TOPMOD_FUZZ_READER_stl
  return read_stl_bytes(bytes, "fuzz.stl");
#elif TOPMOD_FUZZ_READER_ply
  return read_ply_bytes(bytes, "fuzz.ply");
#else
#error "TOPMOD_FUZZ_READER_<format> must be defined"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const topmod::ReadResult r = read(bytes);
    const auto report = topmod::validate(r.mesh);
    if (!report.ok()) {
      std::fprintf(stderr, "fuzz: a successful read gave an invalid mesh\n");
      std::abort();
    }
  } catch (const topmod::IoError&) {
    // The reader's own refusal: what a bad file must give.
  }
  return 0;
}
