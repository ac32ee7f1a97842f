#pragma once
// Finds plugin libraries, checks their manifests and creates plugin objects.
//
// Search order for a class: the library path named in the XML (if any), then every directory
// in SKATE_PLUGIN_PATH (colon-separated), then the install directory (lib/skate/plugins next
// to the running executable, which is also where the build tree puts them).
// A plugin object keeps its library loaded: objects are always destroyed before the library is
// closed, so unloading never crashes at exit.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "skate/config/config_error.h"
#include "skate/export.h"
#include "skate/plugin/plugin.h"

struct SkatePluginManifest;

namespace skate {

class SKATE_API PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace internal {
class PluginLibrary;
}

// A created plugin; destroys the object through its library, then releases the library.
template <class Interface>
class PluginHandle {
 public:
  PluginHandle() = default;
  PluginHandle(Interface* object, void (*destroy)(void*),
               std::shared_ptr<const internal::PluginLibrary> library, std::string class_name)
      : object_(object),
        destroy_(destroy),
        library_(std::move(library)),
        class_name_(std::move(class_name)) {}
  PluginHandle(PluginHandle&& other) noexcept { *this = std::move(other); }
  PluginHandle& operator=(PluginHandle&& other) noexcept {
    if (this != &other) {
      Reset();
      object_ = other.object_;
      destroy_ = other.destroy_;
      library_ = std::move(other.library_);
      class_name_ = std::move(other.class_name_);
      other.object_ = nullptr;
    }
    return *this;
  }
  ~PluginHandle() { Reset(); }

  void Reset() {
    if (object_ != nullptr) destroy_(static_cast<Plugin*>(object_));
    object_ = nullptr;
    library_.reset();  // after the object: its code lives in the library
  }
  Interface* get() const { return object_; }
  Interface* operator->() const { return object_; }
  Interface& operator*() const { return *object_; }
  explicit operator bool() const { return object_ != nullptr; }
  const std::string& class_name() const { return class_name_; }

 private:
  Interface* object_{nullptr};
  void (*destroy_)(void*){nullptr};
  std::shared_ptr<const internal::PluginLibrary> library_;
  std::string class_name_;
};

struct PluginClassDescription {
  std::string class_name;
  std::string interface_name;
  std::uint32_t interface_version{0};
};

struct PluginLibraryDescription {
  std::string path;
  std::string library_name;
  std::string sdk_version;
  std::uint32_t sdk_abi_version{0};
  std::string build_info;
  std::vector<PluginClassDescription> classes;
  std::string error;  // non-empty when the library could not be used; says why
};

class SKATE_API PluginLoader {
 public:
  // Uses DefaultSearchDirectories().
  PluginLoader();
  explicit PluginLoader(std::vector<std::string> search_directories);
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  // SKATE_PLUGIN_PATH entries, then <dir of executable>/../lib/skate/plugins.
  static std::vector<std::string> DefaultSearchDirectories();
  const std::vector<std::string>& search_directories() const { return search_directories_; }

  // Every plugin library in the search directories, usable or not (for `skate plugins`).
  std::vector<PluginLibraryDescription> Discover();

  // Creates `class_name`, which must implement Interface. `library_path` (may be empty) is the
  // XML's explicit library, tried first; relative paths are resolved against `base_directory`.
  // `required_by` names who asked, e.g. "<estimator> at robot.xml:12". Throws PluginError.
  template <class Interface>
  PluginHandle<Interface> Create(const std::string& class_name, const std::string& library_path,
                                 const std::string& base_directory,
                                 const std::string& required_by) {
    void (*destroy)(void*) = nullptr;
    std::shared_ptr<const internal::PluginLibrary> library;
    void* object = CreateRaw(class_name, Interface::kInterfaceName, Interface::kInterfaceVersion,
                             library_path, base_directory, required_by, &destroy, &library);
    // The manifest check guarantees the object implements Interface.
    return PluginHandle<Interface>(static_cast<Interface*>(static_cast<Plugin*>(object)), destroy,
                                   std::move(library), class_name);
  }

 private:
  void* CreateRaw(const std::string& class_name, const char* interface_name,
                  std::uint32_t interface_version, const std::string& library_path,
                  const std::string& base_directory, const std::string& required_by,
                  void (**destroy)(void*), std::shared_ptr<const internal::PluginLibrary>* library);
  // Opens (or returns the cached) library; throws PluginError naming the problem.
  std::shared_ptr<const internal::PluginLibrary> Open(const std::string& path);
  std::vector<std::string> LibrariesIn(const std::string& directory) const;

  std::vector<std::string> search_directories_;
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

}  // namespace skate
