#include "aircraft_agent/process_title.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace atc {

ProcessTitle::ProcessTitle(int argc, char** argv) {
  if (argc < 1 || argv[0] == nullptr) return;
  // The contiguous strings from argv[0] on: the arguments, then the
  // environment (as the kernel lays them out at exec).
  char* end = argv[0] + std::strlen(argv[0]) + 1;
  for (int i = 1; i < argc && argv[i] == end; ++i) end += std::strlen(argv[i]) + 1;
  std::size_t n = 0;
  while (environ[n] != nullptr) ++n;
  char** copy = new char*[n + 1];  // for the process's life, as the original was
  for (std::size_t i = 0; i < n; ++i) {
    if (environ[i] == end) end += std::strlen(environ[i]) + 1;
    copy[i] = ::strdup(environ[i]);
  }
  copy[n] = nullptr;
  environ = copy;
  area_ = argv[0];
  capacity_ = static_cast<std::size_t>(end - argv[0]) - 1;  // the last NUL stays
}

void ProcessTitle::set(const std::vector<std::string>& args) const {
  if (area_ == nullptr) return;
  // Spaces between the arguments, NULs after: the kernel shows the area up
  // to the end of the original arguments, or, when the title runs past
  // them (their last byte no longer a NUL), up to the title's NUL.
  std::string title;
  for (const std::string& a : args) title += (title.empty() ? "" : " ") + a;
  const std::size_t n = std::min(title.size(), capacity_);
  std::memcpy(area_, title.data(), n);
  std::memset(area_ + n, 0, capacity_ + 1 - n);
}

}  // namespace atc
