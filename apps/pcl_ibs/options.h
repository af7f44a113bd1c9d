#pragma once
// A small, strict option parser for the subcommands: positional arguments, "--name value"
// options and "--flag" switches; anything unknown is an error, never silently ignored.
#include <Eigen/Core>

#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl_ibs_cli {

class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Options {
public:
  /** valued: options that take a value; flags: switches. Throws UsageError. */
  Options(int argc, char** argv, const std::set<std::string>& valued,
          const std::set<std::string>& flags);

  bool help() const { return help_; }
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) || set_flags_.count(name); }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  /** Every value of an option given several times, in order (get returns the last). */
  std::vector<std::string> getAll(const std::string& name) const;
  /** Whole number in [0, max]; UsageError naming the option otherwise. */
  unsigned long getCount(const std::string& name, unsigned long fallback,
                         unsigned long max = 1000000000UL) const;
  /** A finite decimal number; UsageError naming the option otherwise. */
  double getNumber(const std::string& name, double fallback) const;
  int getInt(const std::string& name, int fallback) const;
  /** Sets `value` to the option's number when it is given; UsageError "--name must be in [min,
   * max]" (then `why`) unless `value` is in that range then. */
  template <typename T>
  void readNumber(const std::string& name, T& value, double min, double max,
                  const char* why = "") const {
    value = static_cast<T>(getNumber(name, static_cast<double>(value)));
    if (!(value >= min && value <= max))
      throwOutOfRange(name, min, max, why);
  }
  /** UsageError naming the first option given that is not in `allowed` ("--x does not apply to
   * <what>"): for commands whose subcommands take different options. */
  void requireOnly(const std::set<std::string>& allowed, const std::string& what) const;

private:
  [[noreturn]] static void throwOutOfRange(const std::string& name, double min, double max,
                                           const char* why);
  bool help_ = false;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> all_values_;
  std::set<std::string> set_flags_;
};

/** A command's option names: those that take a value, and the switches. */
struct OptionNames {
  std::set<std::string> valued, flags;
};

/** The options a usage text documents, read from it as docopt reads one, so that a command's
 * usage text is the one list of its options: every line that starts with two spaces and "--"
 * lists options ("  --name ARG, --other ARG   help"); an option whose next word is an argument
 * (a word with a capital, a digit or one of "|,=.:", like N, F.pcd, x,y,z, as-is|mosd) takes a
 * value, any other is a switch. */
OptionNames documentedOptions(const std::string& usage);

/** Runs a subcommand the way every one runs: parse the options `usage` documents (and
 * `undocumented`), --help, quiet PCL, and every error as one line "pcl_ibs <name>: error: ..."
 * with exit 2 for usage errors and 1 otherwise. */
int runCommand(const char* name, const std::string& usage, int argc, char** argv,
               const std::function<int(const Options&)>& body,
               const OptionNames& undocumented = {});

/** The union of option names and more: the options a subcommand may take (requireOnly). */
std::set<std::string> unite(std::initializer_list<const std::set<std::string>*> groups,
                            std::initializer_list<const char*> more = {});

/** A unit direction from "x,y,z" (UsageError naming --option unless three finite numbers, not
 * all zero). */
Eigen::Vector3f parseAxis(const char* option, const std::string& text);

/** Refuses (UsageError) to write over an existing file unless allowed, and checks up front that
 * the folder can be written, so a long run does not fail at its last step. */
void checkWritableOutput(const std::string& path, bool overwrite);

/** `text` with every "{name}" of `values` replaced by its value: usage texts name the
 * library's defaults this way, so they are stated once, in the library. */
std::string fillDefaults(std::string text, const std::map<std::string, std::string>& values);

/** A default in a usage text: %g ("0.05", not std::to_string's "0.050000"). */
std::string shortNumber(double value);

} // namespace pcl_ibs_cli
