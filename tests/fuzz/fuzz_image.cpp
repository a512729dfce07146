// libFuzzer target for the image reader (image/image.h): any input decodes into an image
// of the size its header declared, or is refused with an IoError.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "dlfl/errors.h"
#include "image/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const topmod::RgbaImage image =
        topmod::decode_image(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.png");
    if (image.rgba.size() != size_t(image.width) * size_t(image.height) * 4) std::abort();
  } catch (const topmod::IoError&) {
  }
  return 0;
}
