// The image on the mps2-an385 board: transcript and notes through
// semihosting, tables written to files on the host.
#include "board.hpp"
#include "platform.hpp"

void image::out(const char* line) { kingpin::board::write_stdout_line(line); }
void image::note(const char* line) { kingpin::board::write_stderr_line(line); }
int image::file_create(const char* name) { return kingpin::board::file_create(name); }
bool image::file_write(int file, const uint8_t* bytes, size_t length) {
  return kingpin::board::file_write(file, bytes, length);
}
bool image::file_close(int file) { return kingpin::board::file_close(file); }

int kingpin::board::image_main() { return image::run(); }
