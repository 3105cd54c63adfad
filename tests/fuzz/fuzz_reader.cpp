// libFuzzer harness: feeds arbitrary bytes to plaster's reader for one file format (chosen at
// build time by PLASTER_FUZZ_EXTENSION). Refusing the input (InputError) is the expected outcome;
// anything else that escapes, or any sanitizer report, is a bug.
#include "io/hex_mesh_io.h"
#include "io/surface_io.h"
#include "mesher/core/error.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("plaster-fuzz-" + std::to_string(getpid()) + PLASTER_FUZZ_EXTENSION))
                                      .string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const std::string extension = PLASTER_FUZZ_EXTENSION;
  try {
    if (extension == ".vtu" || extension == ".vtk")
      plaster::io::read_hex_mesh(path);
    else
      plaster::io::read_surface(path);
  } catch (const plaster::InputError&) {
  }
  return 0;
}
