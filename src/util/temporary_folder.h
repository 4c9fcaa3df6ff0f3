#pragma once
// A fresh folder under $TMPDIR (else /tmp) that goes, with everything in it, when this object
// does: however the scope ends (returned, threw). A process killed outright leaves it.
#include <string>

namespace fleetplay {

class TemporaryFolder {
 public:
  // PREFIX-XXXXXX; InputError when it cannot be made.
  explicit TemporaryFolder(const std::string& prefix);
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace fleetplay
