#pragma once
// The replay's arrays as data.js carries them: little-endian IEEE 754 float32, base64 (RFC 4648,
// with padding) — what the page's atob() and a Float32Array view decode without a library.

#include <string>
#include <vector>

namespace skate::view {

std::string Base64Float32(const std::vector<float>& values);

}  // namespace skate::view
