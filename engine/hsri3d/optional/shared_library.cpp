#include "hsri3d/optional/shared_library.h"

#include <dlfcn.h>
#include <link.h>

#include <string_view>

namespace hsri3d::optional {

SharedLibrary SharedLibrary::open(const LibraryName& name, bool global) {
  const int flags = RTLD_NOW | (global ? RTLD_GLOBAL : RTLD_LOCAL);
  void* handle = nullptr;
  if (name.path && *name.path) handle = dlopen(name.path, flags);
  if (!handle) handle = dlopen(name.soname, flags);
  if (!handle) {
    const char* why = dlerror();
    throw OptionalLibraryError(std::string(name.purpose) + " need " + name.soname + " (Debian's " +
                               name.package +
                               "), which could not be loaded: " + (why ? why : "no reason given"));
  }
  return SharedLibrary(handle, name);
}

void* SharedLibrary::symbol(const char* symbol_name) const {
  dlerror();  // clear an earlier error: a symbol's address may be null
  void* p = dlsym(handle_, symbol_name);
  if (const char* why = dlerror(); why || !p)
    throw OptionalLibraryError(std::string(name_.soname) + " (" + name_.purpose + ") has no " +
                               symbol_name + ": " + (why ? why : "null address") +
                               "; the installed " + name_.package +
                               " is not the version hsri3d was built with");
  return p;
}

bool loaded(const char* soname) {
  struct Search {
    std::string_view soname;
    bool found = false;
  } search{soname};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        const std::string_view path = info->dlpi_name ? info->dlpi_name : "";
        const auto slash = path.rfind('/');
        const std::string_view file =
            slash == std::string_view::npos ? path : path.substr(slash + 1);
        // the loaded file is the soname itself or a name that begins with it (libx.so.2.11600.0)
        if (file.substr(0, s->soname.size()) == s->soname) s->found = true;
        return s->found ? 1 : 0;
      },
      &search);
  return search.found;
}

}  // namespace hsri3d::optional
