// Shared plumbing of the examples: command-line options, the key=value summary, a timer, a limit
// on the threads.
#ifndef DS_EXAMPLE_SUPPORT_H
#define DS_EXAMPLE_SUPPORT_H

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ds_example {

/// Parses `[positional...] [--name value]... [--flag]...` against a list of known options.
/// Throws std::invalid_argument with one clear line on an unknown option or a missing value.
class Command_line
{
public:
  struct Option
  {
    std::string name;        // without the dashes
    std::string value_name;  // empty for a flag
    std::string help;
    std::string default_value;
  };

  Command_line(std::string program, std::string usage, std::vector<Option> options)
    : program_(std::move(program)), usage_(std::move(usage)), options_(std::move(options))
  {}

  /// Returns false when --help was asked (the help is printed).
  bool parse(int argc, char** argv)
  {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if(a == "--help" || a == "-h") {
        print_help(std::cout);
        return false;
      }
      if(a.rfind("--", 0) == 0) {
        const std::string name = a.substr(2);
        const Option* o = find(name);
        if(o == nullptr)
          throw std::invalid_argument("unknown option '" + a + "' (see --help)");
        if(o->value_name.empty()) {
          values_[name] = "1";
        } else {
          if(i + 1 >= argc)
            throw std::invalid_argument("option '" + a + "' needs a value " + o->value_name);
          values_[name] = argv[++i];
          repeated_[name].push_back(values_[name]);
        }
      } else {
        positional_.push_back(a);
      }
    }
    return true;
  }

  std::string positional(std::size_t i, const std::string& fallback) const
  {
    return i < positional_.size() ? positional_[i] : fallback;
  }
  std::size_t number_of_positionals() const { return positional_.size(); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::string get(const std::string& name) const
  {
    const auto it = values_.find(name);
    if(it != values_.end())
      return it->second;
    const Option* o = find(name);
    return o ? o->default_value : std::string();
  }
  /// Every value given to a repeatable option, in order (empty when not given).
  std::vector<std::string> get_all(const std::string& name) const
  {
    const auto it = repeated_.find(name);
    return it != repeated_.end() ? it->second : std::vector<std::string>();
  }
  template <class T>
  T get_as(const std::string& name) const
  {
    std::istringstream is(get(name));
    T t{};
    if(!(is >> t) || !is.eof())
      throw std::invalid_argument("option '--" + name + "' has a bad value '" + get(name) + "'");
    return t;
  }

  void print_help(std::ostream& os) const
  {
    os << "usage: " << program_ << ' ' << usage_ << "\noptions:\n";
    for(const Option& o : options_) {
      std::string left = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
      os << left << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << o.help;
      if(!o.default_value.empty())
        os << " (default " << o.default_value << ")";
      os << '\n';
    }
    os << "  --help                    this help\n";
  }

private:
  const Option* find(const std::string& name) const
  {
    for(const Option& o : options_)
      if(o.name == name)
        return &o;
    return nullptr;
  }
  std::string program_, usage_;
  std::vector<Option> options_;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string> > repeated_;
};

/// A wall-clock timer for the `seconds=` keys.
class Timer
{
public:
  Timer() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

private:
  std::chrono::steady_clock::time_point start_;
};

/// While it lives, TBB runs at most `threads` threads (0: all cores; `--threads`). Throws
/// std::invalid_argument when `threads` is negative.
class Thread_limit
{
public:
  explicit Thread_limit(int threads)
  {
    if(threads < 0)
      throw std::invalid_argument("--threads must be at least 0");
#ifdef CGAL_LINKED_WITH_TBB
    if(threads > 0)
      limit_.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, std::size_t(threads)));
#endif
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> limit_;
#endif
};

/// Prints `key=value` on stdout (the summary that scripts read).
template <class T>
void summary(const std::string& key, const T& value)
{
  std::cout << key << '=' << value << '\n';
}

/// The `n` comma-separated numbers of an option's value (`--seed x,y,z,r`), or an error that says
/// what `option` needs (`fields`, e.g. "x,y,z,r").
inline std::vector<double> parse_numbers(const std::string& text, std::size_t n, const std::string& option,
                                         const std::string& fields)
{
  std::istringstream is(text);
  std::vector<double> v(n);
  for(std::size_t i = 0; i < n; ++i) {
    char comma = ',';
    if((i > 0 && !(is >> comma)) || comma != ',' || !(is >> v[i]))
      throw std::invalid_argument("--" + option + " needs " + fields + " (got '" + text + "')");
  }
  is >> std::ws;
  if(!is.eof())
    throw std::invalid_argument("--" + option + " needs " + fields + " (got '" + text + "')");
  return v;
}

inline std::string default_data(const std::string& relative) { return std::string(DS_DATA_DIR) + "/" + relative; }

inline std::string extension(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  if(dot == std::string::npos)
    return std::string();
  std::string e = path.substr(dot + 1);
  for(char& c : e)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

} // namespace ds_example

#endif
