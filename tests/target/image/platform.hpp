// What the image needs from the platform it runs on: the transcript
// (standard output), notes (standard error) and files for the tables. The
// mps2-an385 build uses semihosting; the host build of the same image uses
// stdio, so the two runs can be compared byte for byte.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace image {

void out(const char* line);   // one transcript line; the newline is added
void note(const char* line);  // one diagnostic line

int file_create(const char* name);  // -1 when it cannot
bool file_write(int file, const uint8_t* bytes, size_t length);
bool file_close(int file);

// The image: configure, run the canned sensor sequence, check; 0 when every
// self-check passed.
int run();

}  // namespace image
