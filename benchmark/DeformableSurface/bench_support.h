// Shared plumbing of the benchmarks: a timer, the resident memory, and one table printed and
// written as CSV.
#ifndef DS_BENCH_SUPPORT_H
#define DS_BENCH_SUPPORT_H

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace ds_bench {

inline double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The resident set size of the process in MiB (Linux /proc/self/statm).
inline double resident_mib()
{
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return double(pages_resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// `v` with `digits` digits after the point, for the table.
inline std::string fixed(double v, int digits)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

/// A table of strings: printed aligned on stdout, written as CSV.
class Table
{
public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}

  template <class... T>
  void add(const T&... cells)
  {
    std::vector<std::string> row;
    (row.push_back(to_string(cells)), ...);
    rows_.push_back(std::move(row));
  }

  void print(std::ostream& os, const std::string& title) const
  {
    std::vector<std::size_t> w(header_.size());
    for(std::size_t c = 0; c < header_.size(); ++c) {
      w[c] = header_[c].size();
      for(const auto& r : rows_)
        w[c] = std::max(w[c], r[c].size());
    }
    os << "\n" << title << "\n";
    auto line = [&](const std::vector<std::string>& r) {
      for(std::size_t c = 0; c < r.size(); ++c)
        os << (c ? "  " : "") << std::setw(int(w[c])) << (c == 0 ? std::left : std::right) << r[c];
      os << std::right << "\n";
    };
    line(header_);
    for(const auto& r : rows_)
      line(r);
  }

  bool write_csv(const std::string& path) const
  {
    std::ofstream out(path);
    if(!out)
      return false;
    auto line = [&](const std::vector<std::string>& r) {
      for(std::size_t c = 0; c < r.size(); ++c)
        out << (c ? "," : "") << r[c];
      out << "\n";
    };
    line(header_);
    for(const auto& r : rows_)
      line(r);
    return bool(out);
  }

private:
  template <class T>
  static std::string to_string(const T& v)
  {
    std::ostringstream os;
    if constexpr(std::is_floating_point<T>::value)
      os << std::setprecision(4) << v;
    else
      os << v;
    return os.str();
  }
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

} // namespace ds_bench

#endif
