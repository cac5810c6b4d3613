// Copyright (c) 2026 DeformableSurface contributors.
// Runs a fuzz target on files (the seeds and the regression inputs), for the test suite: each
// argument is a file or a directory of files, run in name order.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for(int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if(fs::is_directory(p)) {
      for(const auto& e : fs::directory_iterator(p))
        if(e.is_regular_file())
          files.push_back(e.path());
    } else if(fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "fuzz_main: no file or directory '%s'\n", argv[i]);
      return 1;
    }
  }
  std::sort(files.begin(), files.end());
  for(const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "%s (%zu bytes)\n", f.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs ran\n", files.size());
  return files.empty() ? 1 : 0;
}
