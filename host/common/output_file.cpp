#include "common/output_file.hpp"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "common/input_error.hpp"

namespace kingpin::host {

// An ostream's buffer over a file descriptor that keeps the errno of the
// first failed write (an ofstream forgets why).
class FdBuffer : public std::streambuf {
 public:
  // `owned`: close the descriptor when done.
  FdBuffer(int fd, bool owned) : fd_(fd), owned_(owned) { setp(data_, data_ + sizeof data_); }
  // Standard output's buffer (not owned) is written out at exit whatever
  // happened, as std::cout's would be: rows before an error still arrive.
  ~FdBuffer() override {
    if (owned_ && fd_ >= 0) ::close(fd_);
    if (!owned_) drain();
  }
  FdBuffer(const FdBuffer&) = delete;
  FdBuffer& operator=(const FdBuffer&) = delete;

  // Writes what is buffered (and closes an owned descriptor): 0, or the
  // first failure's errno.
  int finish() {
    drain();
    if (owned_ && fd_ >= 0) {
      if (::close(fd_) != 0 && error_ == 0) error_ = errno;
      fd_ = -1;
    }
    return error_;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* p = pbase();
    size_t n = static_cast<size_t>(pptr() - pbase());
    while (n > 0 && error_ == 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0) {
        if (errno != EINTR) error_ = errno;
        continue;
      }
      p += w;
      n -= static_cast<size_t>(w);
    }
    setp(data_, data_ + sizeof data_);
    return error_ == 0;
  }

  int fd_;
  bool owned_;
  int error_ = 0;
  char data_[1 << 16];
};

namespace {

// The OutputFiles alive in this process, to refuse two with one target.
std::vector<const OutputFile*>& open_outputs() {
  static std::vector<const OutputFile*> files;
  return files;
}

// "/resolved/dir/name" for `target` (a file that may not exist yet).
std::string identity_of(const std::string& target) {
  const size_t slash = target.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "."
                          : slash == 0               ? "/"
                                                     : target.substr(0, slash);
  char resolved[PATH_MAX];
  const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
  return (::realpath(dir.c_str(), resolved) != nullptr ? std::string(resolved) : dir) + "/" + base;
}

mode_t creation_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return static_cast<mode_t>(0666 & ~mask);
}

}  // namespace

OutputFile::OutputFile(const std::string& path, const std::string& what,
                       const std::vector<std::string>& inputs)
    : path_(path), what_(what), target_(path) {
  if (path.empty())
    throw InputError(what + ": the file name is empty (write - for standard output)");
  struct stat out {};
  const bool exists = ::stat(path.c_str(), &out) == 0;
  mode_t mode = creation_mode();
  if (exists) {
    for (const std::string& input : inputs) {
      struct stat in {};
      if (::stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
        throw InputError(what + " " + path + ": is the input " + input +
                         "; refusing to write over it");
    }
    if (S_ISDIR(out.st_mode)) fail("cannot write", EISDIR);
    in_place_ = !S_ISREG(out.st_mode);
    mode = out.st_mode & 07777;
  }
  int fd = -1;
  if (in_place_) {
    write_path_ = path;
    fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) fail("cannot open for writing", errno);
  } else {
    struct stat link {};
    char resolved[PATH_MAX];
    if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode) &&
        ::realpath(path.c_str(), resolved) != nullptr)
      target_ = resolved;
    identity_ = identity_of(target_);
    for (const OutputFile* other : open_outputs()) {
      struct stat theirs {};
      const bool same_file = exists && ::stat(other->target_.c_str(), &theirs) == 0 &&
                             theirs.st_dev == out.st_dev && theirs.st_ino == out.st_ino;
      if (same_file || other->identity_ == identity_)
        throw InputError(what + " " + path + ": is also the file of " + other->what_ + " " +
                         other->path_ + "; give each output its own file");
    }
    const size_t slash = target_.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : target_.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? target_ : target_.substr(slash + 1);
    std::string name = dir + "." + base + ".XXXXXX";
    fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd < 0) fail("cannot create", errno);
    write_path_ = name;
    if (::fchmod(fd, mode) != 0) {
      const int error = errno;
      ::close(fd);
      ::unlink(write_path_.c_str());
      fail("cannot create", error);
    }
  }
  buffer_ = std::make_unique<FdBuffer>(fd, /*owned=*/true);
  stream_ = std::make_unique<std::ostream>(buffer_.get());
  if (!in_place_) open_outputs().push_back(this);
}

OutputFile::~OutputFile() {
  std::vector<const OutputFile*>& open = open_outputs();
  open.erase(std::remove(open.begin(), open.end(), this), open.end());
  if (committed_) return;
  stream_.reset();
  buffer_.reset();  // closes
  if (!in_place_) ::unlink(write_path_.c_str());
}

std::ostream& OutputFile::stream() { return *stream_; }

void OutputFile::commit() {
  if (committed_) return;
  stream_->flush();
  const int error = buffer_->finish();
  if (error != 0) fail("write failed", error);
  if (!in_place_ && ::rename(write_path_.c_str(), target_.c_str()) != 0)
    fail("cannot replace", errno);
  committed_ = true;
}

void OutputFile::fail(const std::string& doing, int error) const {
  throw OutputError(path_ + ": " + doing + ": " + std::strerror(error));
}

namespace {

FdBuffer& standard_output_buffer() {
  static FdBuffer buffer(STDOUT_FILENO, /*owned=*/false);
  return buffer;
}

}  // namespace

std::ostream& standard_output() {
  static std::ostream stream(&standard_output_buffer());
  return stream;
}

void finish_standard_output() {
  standard_output().flush();
  if (const int error = standard_output_buffer().finish())
    throw OutputError(std::string("standard output: ") + std::strerror(error));
  errno = 0;
  std::cout.flush();
  int error = errno;
  if (std::fflush(stdout) != 0) error = errno;
  if (!std::cout || std::ferror(stdout))
    throw OutputError(std::string("standard output: ") +
                      (error != 0 ? std::strerror(error) : "write failed"));
}

}  // namespace kingpin::host
