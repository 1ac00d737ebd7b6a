#pragma once
// Shared libraries opened at run time, plug-ins and the render module alike: every symbol bound when opened, none
// offered to the libraries opened after them.

#include <string>

namespace xquad {

/// Opens the shared library at `path` (a dependency it lacks fails here, not at a first call). nullptr, with the
/// loader's reason in `*why`, when it cannot be opened. A library in use stays open for good: registries and
/// tables point into it.
void* OpenSharedLibrary(const std::string& path, std::string* why);

/// The address of the extern "C" symbol `name` in `library`, or nullptr.
void* FindSymbol(void* library, const char* name);

/// Closes a library refused before anything in it was used.
void CloseSharedLibrary(void* library);

}  // namespace xquad
