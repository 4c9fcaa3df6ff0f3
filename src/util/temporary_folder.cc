#include "util/temporary_folder.h"

#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <filesystem>
#include <system_error>

#include "util/input_error.h"

namespace fleetplay {

TemporaryFolder::TemporaryFolder(const std::string& prefix) {
  std::error_code error;
  const std::filesystem::path parent = std::filesystem::temp_directory_path(error);
  if (error) {
    const char* tmpdir = std::getenv("TMPDIR");
    throw InputError("cannot create a temporary folder: TMPDIR=" + std::string(tmpdir ? tmpdir : "") +
                     " is not a folder (" + error.message() + ")");
  }
  std::string tmpl = (parent / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) throw InputError("cannot create a temporary folder " + tmpl + ": " + std::strerror(errno));
  path_ = tmpl;
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ignored;  // a destructor must not throw; what cannot go stays
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace fleetplay
