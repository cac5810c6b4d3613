// Copyright (c) 2026 DeformableSurface contributors.
// Fuzz target: the examples' picture readers (PGM P2/P5, 8-bit PNG through zlib) on any bytes. A
// picture read must have the size it claims and finite pixels; anything but a runtime_error naming
// the file is a bug.
#include "../../../examples/DeformableSurface/example_images.h"
#include "fuzz_support.h"

#include <cmath>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for(const bool png : {true, false}) {
    ds_fuzz::documented([&] {
      const ds_example::Gray_image im = png ? ds_example::detail::read_png("fuzz.png", bytes)
                                            : ds_example::detail::read_pgm("fuzz.pgm", bytes);
      ds_fuzz::require(im.width > 0 && im.height > 0, "a picture without pixels");
      ds_fuzz::require(im.pixels.size() == im.width * im.height, "a picture of the wrong size");
      for(double p : im.pixels)
        ds_fuzz::require(std::isfinite(p), "a non-finite pixel");
    });
  }
  return 0;
}
