// The image on the host: the same program as on the target, over stdio.
#include <cstdio>

#include "platform.hpp"

namespace {
std::FILE* g_file = nullptr;  // the image writes one file at a time
}  // namespace

void image::out(const char* line) { std::printf("%s\n", line); }
void image::note(const char* line) { std::fprintf(stderr, "%s\n", line); }

int image::file_create(const char* name) {
  if (g_file != nullptr) return -1;
  g_file = std::fopen(name, "wb");
  return g_file == nullptr ? -1 : 0;
}

bool image::file_write(int, const uint8_t* bytes, size_t length) {
  return g_file != nullptr && std::fwrite(bytes, 1, length, g_file) == length;
}

bool image::file_close(int) {
  const bool ok = g_file != nullptr && std::fclose(g_file) == 0;
  g_file = nullptr;
  return ok;
}

int main() { return image::run(); }
