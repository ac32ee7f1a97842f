#pragma once
// The binary contract between a plugin library and the loader. A library exports one C entry
// point, `skate_plugin_manifest`, returning a manifest; the loader checks the magic and the SDK
// ABI version before it reads anything else, then each class's interface name and version.
//
// In a plugin library:
//   SKATE_PLUGIN_LIBRARY("my_skates",
//                        SKATE_PLUGIN_CLASS(my::InlineSkate, "my::InlineSkate"))

#include <cstdint>
#include <new>

#include "skate/version.h"

namespace skate {
class Plugin;
}

extern "C" {

inline constexpr std::uint32_t kSkatePluginMagic = 0x534b5445u;  // "SKTE"

struct SkatePluginClassInfo {
  const char* interface_name;  // e.g. "skate::SkateModel"
  std::uint32_t interface_version;
  const char* class_name;  // e.g. "skate::WheelSkate"
  void* (*create)();       // returns a skate::Plugin*, or null if construction failed
  void (*destroy)(void*);
};

// Field order is frozen across ABI versions up to sdk_abi_version; everything after it may
// change with the version, so the loader reads nothing else from a mismatched library.
struct SkatePluginManifest {
  std::uint32_t magic;
  std::uint32_t sdk_abi_version;
  const char* sdk_version;  // e.g. "0.1.0"
  const char* library_name;
  const char* build_info;  // compiler and build date
  std::uint32_t num_classes;
  const SkatePluginClassInfo* classes;
};

typedef const SkatePluginManifest* (*SkatePluginManifestFunction)();
}

#define SKATE_PLUGIN_ENTRY_POINT_NAME "skate_plugin_manifest"

namespace skate::internal {
template <class T>
void* CreatePlugin() {
  // Never let an exception cross the C boundary.
  try {
    return static_cast<Plugin*>(new T());
  } catch (...) {
    return nullptr;
  }
}
template <class T>
void DestroyPlugin(void* object) {
  // Deletes as T (the Plugin* came from CreatePlugin<T>): `delete static_cast<Plugin*>(...)`
  // is not dependent on T, so it is checked here, where Plugin is incomplete (clang:
  // -Wdelete-incomplete, undefined behaviour if it compiled that way).
  delete static_cast<T*>(static_cast<Plugin*>(object));
}
}  // namespace skate::internal

#define SKATE_PLUGIN_CLASS(Class, name)                                                   \
  ::SkatePluginClassInfo {                                                                \
    Class::kInterfaceName, Class::kInterfaceVersion, name,                                \
        &::skate::internal::CreatePlugin<Class>, &::skate::internal::DestroyPlugin<Class> \
  }

#define SKATE_PLUGIN_BUILD_INFO "built with " __VERSION__ " on " __DATE__

#define SKATE_PLUGIN_LIBRARY(library_name, ...)                                             \
  extern "C" __attribute__((visibility("default"))) const ::SkatePluginManifest*            \
  skate_plugin_manifest() {                                                                 \
    static const ::SkatePluginClassInfo kClasses[] = {__VA_ARGS__};                         \
    static const ::SkatePluginManifest kManifest{                                           \
        kSkatePluginMagic, SKATE_SDK_ABI_VERSION,   SKATE_VERSION_STRING,                   \
        library_name,      SKATE_PLUGIN_BUILD_INFO, sizeof(kClasses) / sizeof(kClasses[0]), \
        kClasses};                                                                          \
    return &kManifest;                                                                      \
  }
