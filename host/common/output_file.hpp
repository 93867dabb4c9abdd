// Every file a command writes goes through OutputFile, so that a failed run
// never leaves a clean-looking partial file and a file is never written
// over one of the command's own inputs:
//   - the data goes to a temporary file beside the target (same directory,
//     so the final rename is atomic), renamed onto the target by commit()
//     and removed if the command fails first (no fsync: a crash of the
//     machine may lose the file, never leave half of one under its name);
//   - a target that exists and is not a regular file (/dev/null,
//     /dev/full, a FIFO) is written in place, and a symbolic link's target
//     is replaced, not the link;
//   - a target that is one of the inputs (same device and inode) is refused
//     before anything is written (InputError: exit 2), and so is a target
//     that another OutputFile of the command already writes (`-o F --plot
//     F`): the same file, or the same name in the same directory;
//   - anything the system refuses is an OutputError (exit 1) naming the
//     file and the system's reason (strerror).
// finish_standard_output() gives standard output the same check.
#pragma once

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace kingpin::host {

// A file could not be written: the CLI prints it and exits with status 1.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FdBuffer;

class OutputFile {
 public:
  // `what` names the option in messages ("-o", "--plot"); `inputs` are the
  // files the command reads (ones that do not exist are ignored).
  OutputFile(const std::string& path, const std::string& what,
             const std::vector<std::string>& inputs = {});
  ~OutputFile();  // removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream();
  const std::string& path() const { return path_; }
  // Flushes and closes, then renames onto the target: OutputError if any
  // write failed. Call once, when the command has succeeded.
  void commit();

 private:
  [[noreturn]] void fail(const std::string& doing, int error) const;

  std::string path_;  // as the user gave it, for messages
  std::string what_;
  std::string target_;    // what commit() replaces (a link's target)
  std::string identity_;  // the target's directory, resolved, and name
  std::string write_path_;
  bool in_place_ = false;
  bool committed_ = false;
  std::unique_ptr<FdBuffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
};

// Standard output for a command's data (a CSV, a summary), remembering why
// a write failed, as OutputFile does. Use it, not std::cout, for data.
std::ostream& standard_output();

// Flushes standard output (standard_output(), std::cout and C's stdout);
// OutputError "standard output: REASON" if any write to it failed
// (`> /dev/full`). main() calls it once a command has run.
void finish_standard_output();

}  // namespace kingpin::host
