// Copyright (c) 2026 DeformableSurface contributors.
// What the fuzz targets share: the documented failures an entry point may report (anything else
// escaping is a bug), a check that aborts on garbage, and a scratch file for the readers that
// take a path.
#ifndef DS_FUZZ_SUPPORT_H
#define DS_FUZZ_SUPPORT_H

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace ds_fuzz {

// Runs `f`; the package's documented errors (std::invalid_argument, std::runtime_error, which
// CGAL's readers and the examples' readers also throw) are an answer, not a failure. Returns
// whether `f` ran to the end.
template <class F>
bool documented(F&& f)
{
  try {
    f();
    return true;
  } catch(const std::invalid_argument&) {
  } catch(const std::runtime_error&) {
  }
  return false;
}

// A result that breaks what the entry point promises.
[[noreturn]] inline void garbage(const char* what)
{
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

inline void require(bool ok, const char* what)
{
  if(!ok)
    garbage(what);
}

// `bytes` written to a scratch file of this process with the extension `ext` (".off", ".inr")
inline std::string scratch_file(const std::uint8_t* data, std::size_t size, const std::string& ext)
{
  const std::string path = "/tmp/ds_fuzz_" + std::to_string(::getpid()) + ext;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

// the next little-endian value of type T from the input, 0 when it ran out
template <class T>
T take(const std::uint8_t*& data, std::size_t& size)
{
  T t{};
  if(size < sizeof(T)) {
    size = 0;
    return t;
  }
  unsigned char* out = reinterpret_cast<unsigned char*>(&t);
  for(std::size_t i = 0; i < sizeof(T); ++i)
    out[i] = data[i];
  data += sizeof(T);
  size -= sizeof(T);
  return t;
}

} // namespace ds_fuzz

#endif
