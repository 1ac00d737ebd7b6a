#pragma once
// Where xquad's data (models/, scenarios/) is found at run time: no compile-time source paths.

#include <string>

namespace xquad {

/// The data folder: $XQUAD_DATA_DIR if set, else ../share/xquad beside the executable (an installed tree), else
/// share/xquad beside it (the build tree). "" when none of them holds models/.
const std::string& DataDir();

/// Throws InputError when $XQUAD_DATA_DIR is set but holds no models/ (it is never silently passed over).
void CheckDataDirEnvironment();

/// The folder of the running executable (/proc/self/exe, links resolved); "" when it cannot be read.
std::string ExecutableFolder();

/// Where DataDir looks, in order, for messages.
std::string DataDirSearchText();

/// `path` as given when it names a file from the working directory; else, when relative, the same path under
/// the data folder if a file is there (so `scenarios/paper/sine.yaml` works from any folder); else `path`.
std::string ResolveDataFile(const std::string& path);

}  // namespace xquad
