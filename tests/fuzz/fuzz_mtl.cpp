// libFuzzer target for the MTL reading (the diffuse map lookup of the textured display,
// render/texture_image.h): any text gives a file name or "", never a crash or a sanitizer
// report. A name it gives is resolved against the folder unless it is absolute.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "render/texture_image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const std::vector<std::string>& materials :
       {std::vector<std::string>{}, std::vector<std::string>{"a", "skin"}}) {
    const std::string found = topmod::find_diffuse_map(text, materials, "/fuzz-folder");
    if (!found.empty() && found[0] != '/') {
      std::fprintf(stderr, "fuzz: a relative map was not resolved against the folder: %s\n", found.c_str());
      std::abort();
    }
  }
  return 0;
}
