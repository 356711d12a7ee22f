// Writes the compressed-geometry scenes of the tests (tests/support/
// compressed_gltf.h, untextured so that they stand alone) as fuzzer seeds:
// `vsl-fuzz-seeds DIR`. They are generated, not committed, because only the
// encoders can make them.
#include <cstdio>

#include "support/compressed_gltf.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: vsl-fuzz-seeds DIR\n");
    return 2;
  }
  using vsl::test::Encoding;
  for (Encoding e : {Encoding::Plain, Encoding::Quantized, Encoding::MeshoptQuantized, Encoding::MeshoptFloat,
                     Encoding::DracoLossless, Encoding::DracoQuantized})
    vsl::test::write_compressed_scene(argv[1], e, false);
  return 0;
}
