// A private temporary directory for files a command hands to another
// program (a plot's data and script), removed with them.
#pragma once

#include <string>
#include <vector>

namespace kingpin::host {

class ScratchDir {
 public:
  ScratchDir();  // std::runtime_error when it cannot be made
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  // The path of a new file `name` inside it (`name` is the caller's own,
  // never a user's string).
  std::string file(const std::string& name);

 private:
  std::string path_;
  std::vector<std::string> files_;
};

}  // namespace kingpin::host
