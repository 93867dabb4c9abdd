#include "common/scratch_dir.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace kingpin::host {

ScratchDir::ScratchDir() {
  char tmpl[] = "/tmp/kingpin-XXXXXX";
  if (mkdtemp(tmpl) == nullptr) throw std::runtime_error("cannot create a temporary directory");
  path_ = tmpl;
}

ScratchDir::~ScratchDir() {
  // Best effort: a file that was never written is not there to remove.
  for (const std::string& f : files_) (void)std::remove(f.c_str());
  (void)rmdir(path_.c_str());
}

std::string ScratchDir::file(const std::string& name) {
  files_.push_back(path_ + "/" + name);
  return files_.back();
}

}  // namespace kingpin::host
