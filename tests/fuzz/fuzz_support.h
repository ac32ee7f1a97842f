#pragma once
// Shared by the fuzz targets: a scratch copy of configs/ (every file a symlink to the shipped
// one) so that a fuzzed config's relative references (URDF, world, heights file) resolve as
// they do for the shipped files, and a way to write an input where the project's loaders,
// which take paths, read it.

#include <cstddef>
#include <cstdint>
#include <string>

namespace skate::fuzz {

// The scratch configs/ folder: created once per process under $TMPDIR, removed at exit.
const std::string& ScratchConfigs();

// Writes `size` bytes to `path` (truncating). Aborts when it cannot: the fuzzer would otherwise
// test nothing.
void WriteInput(const std::string& path, const std::uint8_t* data, std::size_t size);

// True when `needle` occurs in the input.
bool Contains(const std::uint8_t* data, std::size_t size, const char* needle);

}  // namespace skate::fuzz
