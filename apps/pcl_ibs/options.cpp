#include "options.h"

#include <pcl/console/print.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <unistd.h>

namespace pcl_ibs_cli {

Options::Options(int argc, char** argv, const std::set<std::string>& valued,
                 const std::set<std::string>& flags) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help_ = true;
    } else if (arg.rfind("--", 0) == 0) {
      const std::string name = arg.substr(2);
      if (flags.count(name)) {
        set_flags_.insert(name);
      } else if (valued.count(name)) {
        if (i + 1 >= argc)
          throw UsageError("option --" + name + " needs a value");
        values_[name] = argv[++i];
        all_values_[name].push_back(values_[name]);
      } else {
        throw UsageError("unknown option " + arg);
      }
    } else {
      positional_.push_back(arg);
    }
  }
}

void Options::requireOnly(const std::set<std::string>& allowed, const std::string& what) const {
  for (const auto& [name, value] : values_)
    if (!allowed.count(name))
      throw UsageError("--" + name + " does not apply to '" + what + "'");
  for (const auto& name : set_flags_)
    if (!allowed.count(name))
      throw UsageError("--" + name + " does not apply to '" + what + "'");
}

std::string Options::get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::vector<std::string> Options::getAll(const std::string& name) const {
  const auto it = all_values_.find(name);
  return it == all_values_.end() ? std::vector<std::string>() : it->second;
}

unsigned long Options::getCount(const std::string& name, unsigned long fallback,
                                unsigned long max) const {
  const auto it = values_.find(name);
  if (it == values_.end())
    return fallback;
  const std::string& s = it->second;
  char* end = nullptr;
  errno = 0;
  const unsigned long v = std::strtoul(s.c_str(), &end, 10);
  if (s.empty() || s[0] == '-' || *end != '\0' || errno == ERANGE)
    throw UsageError("--" + name + " takes a whole number, not '" + s + "'");
  if (v > max)
    throw UsageError("--" + name + " must be at most " + std::to_string(max));
  return v;
}

double Options::getNumber(const std::string& name, double fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end())
    return fallback;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw UsageError("--" + name + " takes a number, not '" + it->second + "'");
  return v;
}

void Options::throwOutOfRange(const std::string& name, double min, double max, const char* why) {
  throw UsageError("--" + name + " must be in [" + shortNumber(min) + ", " + shortNumber(max) +
                   "]" + why);
}

int Options::getInt(const std::string& name, int fallback) const {
  return static_cast<int>(getCount(name, static_cast<unsigned long>(fallback), 1000000000UL));
}

namespace {
/** `word` without the brackets of a synopsis ("[--x", "N]", "(--points") and a list's comma. */
std::string bare(std::string word) {
  while (!word.empty() && (word.front() == '[' || word.front() == '('))
    word.erase(0, 1);
  while (!word.empty() && std::string("]),").find(word.back()) != std::string::npos)
    word.pop_back();
  return word;
}

/** Whether `word`, right after "--name ", is the option's argument rather than help text. */
bool isArgumentWord(const std::string& word) {
  return !word.empty() && word[0] != '-' && word[0] != '[' &&
         word.find_first_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789|,=.:") != std::string::npos;
}
} // namespace

OptionNames documentedOptions(const std::string& usage) {
  OptionNames names;
  bool synopsis = true; // the "usage: ..." lines, up to the first empty line
  std::istringstream lines(usage);
  for (std::string line; std::getline(lines, line);) {
    synopsis = synopsis && !line.empty();
    if (!synopsis && line.compare(0, 4, "  --") != 0)
      continue;
    // An option line lists its options before the first two spaces past its start ("  --a
    // ARG, --b   help"); a synopsis names them anywhere.
    std::istringstream in(synopsis ? line : line.substr(0, line.find("  ", 2)));
    std::vector<std::string> words;
    for (std::string word; in >> word;)
      words.push_back(word);
    for (std::size_t i = 0; i < words.size(); ++i) {
      const std::string word = bare(words[i]);
      if (word.size() < 3 || word.compare(0, 2, "--") != 0)
        continue;
      const std::size_t eq = word.find('=');
      const bool closed = words[i].back() == ']' || words[i].back() == ')'; // "[--flag]"
      const bool valued = eq != std::string::npos ||
                          (!closed && i + 1 < words.size() && isArgumentWord(words[i + 1]));
      (valued ? names.valued : names.flags).insert(word.substr(2, eq - 2));
    }
  }
  for (const auto& name : names.valued) // a name documented both ways takes a value
    names.flags.erase(name);
  return names;
}

int runCommand(const char* name, const std::string& usage, int argc, char** argv,
               const std::function<int(const Options&)>& body, const OptionNames& undocumented) {
  try {
    OptionNames names = documentedOptions(usage);
    names.valued.insert(undocumented.valued.begin(), undocumented.valued.end());
    names.flags.insert(undocumented.flags.begin(), undocumented.flags.end());
    const Options opt(argc, argv, names.valued, names.flags);
    if (opt.help()) {
      std::fputs(usage.c_str(), stdout);
      return 0;
    }
    // Library diagnostics would add lines to what must be one clear error line.
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return body(opt);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "pcl_ibs %s: error: %s\n", name, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcl_ibs %s: error: %s\n", name, e.what());
    return 1;
  }
}

std::set<std::string> unite(std::initializer_list<const std::set<std::string>*> groups,
                            std::initializer_list<const char*> more) {
  std::set<std::string> all(more.begin(), more.end());
  for (const auto* group : groups)
    all.insert(group->begin(), group->end());
  return all;
}

Eigen::Vector3f parseAxis(const char* option, const std::string& text) {
  Eigen::Vector3f v;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%f,%f,%f%c", &v.x(), &v.y(), &v.z(), &tail) != 3 ||
      !v.allFinite() || v.norm() == 0.f)
    throw UsageError(std::string("--") + option + " takes three numbers x,y,z, not '" + text + "'");
  return v.normalized();
}

void checkWritableOutput(const std::string& path, bool overwrite) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec))
    throw UsageError("output '" + path + "' is a directory");
  if (fs::exists(p, ec) && !overwrite)
    throw UsageError("output '" + path + "' exists; pass --overwrite to replace it");
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw UsageError("cannot write '" + path + "': folder '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0 || (fs::exists(p, ec) && ::access(p.c_str(), W_OK) != 0))
    throw UsageError("cannot write '" + path + "': permission denied");
}

std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string fillDefaults(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [name, value] : values)
    for (auto at = text.find("{" + name + "}"); at != std::string::npos;
         at = text.find("{" + name + "}", at + value.size()))
      text.replace(at, name.size() + 2, value);
  return text;
}

} // namespace pcl_ibs_cli
