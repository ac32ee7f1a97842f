#include "fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string_view>

namespace skate::fuzz {
namespace {

namespace fs = std::filesystem;

std::string MakeScratch() {
  std::string dir = (fs::temp_directory_path() / "skate_fuzz_XXXXXX").string();
  if (mkdtemp(dir.data()) == nullptr) {
    std::perror("skate fuzz: mkdtemp");
    std::abort();
  }
  const fs::path source = fs::path(SKATE_SOURCE_DIR) / "configs";
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(source)) {
    const fs::path target = fs::path(dir) / fs::relative(e.path(), source);
    if (e.is_directory()) {
      fs::create_directories(target);
    } else {
      fs::create_symlink(e.path(), target);
    }
  }
  // Remove the folder when the fuzzer (or the replay driver) exits normally.
  static const std::string to_remove = dir;
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(to_remove, ec);
  });
  return dir;
}

}  // namespace

const std::string& ScratchConfigs() {
  static const std::string dir = MakeScratch();
  return dir;
}

void WriteInput(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(("skate fuzz: cannot write " + path).c_str());
    std::abort();
  }
}

bool Contains(const std::uint8_t* data, std::size_t size, const char* needle) {
  const std::string_view haystack(reinterpret_cast<const char*>(data), size);
  return haystack.find(needle) != std::string_view::npos;
}

}  // namespace skate::fuzz
