#pragma once
/// @file
/// A whole file mapped read-only into memory, for files read at every
/// process start (the model: every agent process checks its 670 KB). On
/// this kind of VM a page fault costs ~15 us; a populated file mapping
/// reads the model in 0.3 ms where a copy into a growing string took 6.7 ms.

#include <string>
#include <string_view>

namespace atc {

class MappedFile {
 public:
  /// Maps `path`. Throws std::runtime_error naming the path and the system error.
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  /// The file's bytes, valid while this object lives.
  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace atc
