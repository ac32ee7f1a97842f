#include "skate/plugin/plugin_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "skate/plugin/plugin_abi.h"
#include "skate/version.h"

namespace fs = std::filesystem;

// fs::exists throws on a name the OS refuses (too long, say): a config naming such a file gets
// the same clear "does not exist" error as any missing file (found by config_loader_fuzz).
[[maybe_unused]] static bool PathExists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

namespace skate {
namespace internal {

// An open library whose manifest passed the magic and ABI checks.
class PluginLibrary {
 public:
  PluginLibrary(void* handle, const SkatePluginManifest* manifest, std::string path)
      : handle_(handle), manifest_(manifest), path_(std::move(path)) {}
  ~PluginLibrary() { dlclose(handle_); }
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;
  const SkatePluginManifest& manifest() const { return *manifest_; }
  const std::string& path() const { return path_; }

 private:
  void* handle_;
  const SkatePluginManifest* manifest_;
  std::string path_;
};

}  // namespace internal

struct PluginLoader::Cache {
  std::map<std::string, std::shared_ptr<const internal::PluginLibrary>> libraries;
};

namespace {

std::string ExecutableDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::string Canonical(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

std::string Describe(const SkatePluginClassInfo& info) {
  std::ostringstream out;
  out << info.class_name << " (" << info.interface_name << " v" << info.interface_version << ")";
  return out.str();
}

}  // namespace

PluginLoader::PluginLoader() : PluginLoader(DefaultSearchDirectories()) {}

PluginLoader::PluginLoader(std::vector<std::string> search_directories)
    : search_directories_(std::move(search_directories)), cache_(std::make_unique<Cache>()) {}

// Libraries close after every object: handles hold the library, the cache is released last.
PluginLoader::~PluginLoader() = default;

std::vector<std::string> PluginLoader::DefaultSearchDirectories() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("SKATE_PLUGIN_PATH")) {
    std::stringstream in(env);
    std::string dir;
    while (std::getline(in, dir, ':')) {
      if (!dir.empty()) dirs.push_back(dir);
    }
  }
  const std::string exe_dir = ExecutableDirectory();
  if (!exe_dir.empty()) {
    dirs.push_back(Canonical((fs::path(exe_dir) / ".." / "lib" / "skate" / "plugins").string()));
  }
  return dirs;
}

std::vector<std::string> PluginLoader::LibrariesIn(const std::string& directory) const {
  std::vector<std::string> paths;
  std::error_code ec;
  for (fs::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    if (p.extension() == ".so" && it->is_regular_file(ec)) paths.push_back(p.string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::shared_ptr<const internal::PluginLibrary> PluginLoader::Open(const std::string& path_in) {
  const std::string path = Canonical(path_in);
  if (auto it = cache_->libraries.find(path); it != cache_->libraries.end()) return it->second;
  if (!PathExists(path)) throw PluginError("plugin library '" + path + "' does not exist");
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw PluginError("cannot load plugin library '" + path + "': " + dlerror());
  }
  auto entry =
      reinterpret_cast<SkatePluginManifestFunction>(dlsym(handle, SKATE_PLUGIN_ENTRY_POINT_NAME));
  if (entry == nullptr) {
    dlclose(handle);
    throw PluginError("'" + path + "' is not a Skate plugin library: it exports no '" +
                      SKATE_PLUGIN_ENTRY_POINT_NAME +
                      "' entry point (declare its classes with SKATE_PLUGIN_LIBRARY)");
  }
  const SkatePluginManifest* manifest = entry();
  if (manifest == nullptr || manifest->magic != kSkatePluginMagic) {
    dlclose(handle);
    throw PluginError("'" + path +
                      "': the '" SKATE_PLUGIN_ENTRY_POINT_NAME
                      "' entry point does not return a Skate plugin manifest");
  }
  if (manifest->sdk_abi_version != SKATE_SDK_ABI_VERSION) {
    const std::uint32_t theirs = manifest->sdk_abi_version;
    dlclose(handle);
    throw PluginError("plugin library '" + path + "' was built against Skate SDK ABI version " +
                      std::to_string(theirs) + ", but this program uses SDK ABI version " +
                      std::to_string(SKATE_SDK_ABI_VERSION) +
                      " (Skate " SKATE_VERSION_STRING "); rebuild the plugin against this SDK");
  }
  auto library = std::make_shared<const internal::PluginLibrary>(handle, manifest, path);
  cache_->libraries.emplace(path, library);
  return library;
}

std::vector<PluginLibraryDescription> PluginLoader::Discover() {
  std::vector<PluginLibraryDescription> found;
  for (const std::string& dir : search_directories_) {
    for (const std::string& path : LibrariesIn(dir)) {
      PluginLibraryDescription d;
      d.path = path;
      try {
        const auto library = Open(path);
        const SkatePluginManifest& m = library->manifest();
        d.library_name = m.library_name;
        d.sdk_version = m.sdk_version;
        d.sdk_abi_version = m.sdk_abi_version;
        d.build_info = m.build_info;
        for (std::uint32_t i = 0; i < m.num_classes; ++i) {
          d.classes.push_back({m.classes[i].class_name, m.classes[i].interface_name,
                               m.classes[i].interface_version});
        }
      } catch (const PluginError& e) {
        d.error = e.what();
      }
      found.push_back(std::move(d));
    }
  }
  return found;
}

void* PluginLoader::CreateRaw(const std::string& class_name, const char* interface_name,
                              std::uint32_t interface_version, const std::string& library_path,
                              const std::string& base_directory, const std::string& required_by,
                              void (**destroy)(void*),
                              std::shared_ptr<const internal::PluginLibrary>* library_out) {
  // Candidate libraries in search order; the XML's own library first.
  std::vector<std::string> candidates;
  std::vector<std::string> searched;
  if (!library_path.empty()) {
    fs::path p(library_path);
    if (p.is_relative() && !base_directory.empty()) p = fs::path(base_directory) / p;
    candidates.push_back(p.string());
    searched.push_back(p.string() + " (library named in the XML)");
  }
  for (const std::string& dir : search_directories_) {
    searched.push_back(dir + "/*.so");
    for (std::string& lib : LibrariesIn(dir)) candidates.push_back(std::move(lib));
  }

  std::vector<std::string> found_classes;
  std::vector<std::string> problems;
  for (const std::string& path : candidates) {
    std::shared_ptr<const internal::PluginLibrary> library;
    try {
      library = Open(path);
    } catch (const PluginError& e) {
      // An explicitly named library that fails is the answer; others are only reported.
      if (!library_path.empty() && &path == &candidates.front()) {
        throw PluginError(required_by + ": " + e.what());
      }
      problems.push_back(e.what());
      continue;
    }
    const SkatePluginManifest& m = library->manifest();
    for (std::uint32_t i = 0; i < m.num_classes; ++i) {
      const SkatePluginClassInfo& info = m.classes[i];
      found_classes.push_back(Describe(info) + " in " + library->path());
      if (class_name != info.class_name) continue;
      if (std::string(info.interface_name) != interface_name) {
        throw PluginError(required_by + ": class '" + class_name + "' in '" + library->path() +
                          "' implements " + info.interface_name + ", but " + interface_name +
                          " is needed here");
      }
      if (info.interface_version != interface_version) {
        throw PluginError(required_by + ": class '" + class_name + "' in '" + library->path() +
                          "' implements " + interface_name + " version " +
                          std::to_string(info.interface_version) + ", but this program uses " +
                          interface_name + " version " + std::to_string(interface_version));
      }
      void* object = info.create();
      if (object == nullptr) {
        throw PluginError(required_by + ": constructing '" + class_name + "' from '" +
                          library->path() + "' failed");
      }
      *destroy = info.destroy;
      *library_out = std::move(library);
      return object;
    }
  }
  std::ostringstream msg;
  msg << required_by << ": no plugin class '" << class_name << "' implementing " << interface_name
      << " was found.\n  searched (in order):";
  for (const std::string& s : searched) msg << "\n    " << s;
  if (search_directories_.empty()) msg << "\n    (no directories: set SKATE_PLUGIN_PATH)";
  msg << "\n  classes found:";
  if (found_classes.empty()) msg << " none";
  for (const std::string& c : found_classes) msg << "\n    " << c;
  for (const std::string& p : problems) msg << "\n  skipped: " << p;
  throw PluginError(msg.str());
}

}  // namespace skate
