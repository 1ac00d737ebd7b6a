#include "config/shared_library.h"

#include <dlfcn.h>

namespace xquad {

void* OpenSharedLibrary(const std::string& path, std::string* why) {
  void* library = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* reason = ::dlerror();
    *why = reason != nullptr ? reason : "unknown reason";
  }
  return library;
}

void* FindSymbol(void* library, const char* name) { return ::dlsym(library, name); }

void CloseSharedLibrary(void* library) { ::dlclose(library); }

}  // namespace xquad
