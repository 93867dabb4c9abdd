// Console and file output through newlib's POSIX-style calls, which
// librdimon turns into ARM semihosting requests to QEMU.
#include <fcntl.h>
#include <string.h>
#include <unistd.h>

#include "board.hpp"

namespace kingpin::board {
namespace {

void write_all(int fd, const char* text, size_t length) {
  while (length > 0) {  // semihosting writes everything or fails
    const ssize_t n = write(fd, text, length);
    if (n <= 0) return;
    text += n;
    length -= static_cast<size_t>(n);
  }
}

}  // namespace

void write_stdout(const char* text, size_t length) { write_all(1, text, length); }
void write_stderr(const char* text, size_t length) { write_all(2, text, length); }

void write_stdout_line(const char* text) {
  write_all(1, text, strlen(text));
  write_all(1, "\n", 1);
}

void write_stderr_line(const char* text) {
  write_all(2, text, strlen(text));
  write_all(2, "\n", 1);
}

int file_create(const char* name) { return open(name, O_WRONLY | O_CREAT | O_TRUNC, 0644); }

bool file_write(int file, const uint8_t* bytes, size_t length) {
  return write(file, bytes, length) == static_cast<ssize_t>(length);
}

bool file_close(int file) { return close(file) == 0; }

}  // namespace kingpin::board
