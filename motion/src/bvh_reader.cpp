#include <pcl/ibs/motion/bvh_reader.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

namespace pcl {
namespace ibs {

const char* channelName(Channel channel) {
  switch (channel) {
  case Channel::Xposition:
    return "Xposition";
  case Channel::Yposition:
    return "Yposition";
  case Channel::Zposition:
    return "Zposition";
  case Channel::Xrotation:
    return "Xrotation";
  case Channel::Yrotation:
    return "Yrotation";
  case Channel::Zrotation:
    return "Zrotation";
  }
  return "?";
}

int Skeleton::find(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name)
      return static_cast<int>(i);
  return -1;
}

namespace {

/** Whitespace-separated words with the line each came from; the BVH grammar is word-based
 * except for joint names (rest of the line) and frames (one line each). */
class Lexer {
public:
  Lexer(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  /** The next word, or "" at the end of the input. */
  std::string next() {
    while (pos_ >= words_.size()) {
      if (!readLine())
        return {};
      split();
    }
    return words_[pos_++];
  }
  /** The words left on the current line, joined by one space ("" if none). */
  std::string restOfLine() {
    std::string out;
    for (; pos_ < words_.size(); ++pos_)
      out += (out.empty() ? "" : " ") + words_[pos_];
    return out;
  }
  /** Next line as raw text (after the current line is used up); false at the end. */
  bool nextRawLine(std::string& text) {
    words_.clear();
    pos_ = 0;
    if (!readLine())
      return false;
    text = line_;
    return true;
  }
  std::size_t line() const { return line_number_; }

  [[noreturn]] void fail(const std::string& what) const { failAt(line_number_, what); }
  [[noreturn]] void failAt(std::size_t line, const std::string& what) const {
    std::string text = "'" + name_ + "':" + std::to_string(line) + ": " + what;
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    throw BVHError(text);
  }

private:
  bool readLine() {
    if (!std::getline(in_, line_))
      return false;
    ++line_number_;
    if (!line_.empty() && line_.back() == '\r') // files written on Windows
      line_.pop_back();
    return true;
  }
  void split() {
    words_.clear();
    pos_ = 0;
    std::istringstream words(line_);
    for (std::string w; words >> w;)
      words_.push_back(w);
  }

  std::istream& in_;
  std::string name_;
  std::string line_;
  std::size_t line_number_ = 0;
  std::vector<std::string> words_;
  std::size_t pos_ = 0;
};

enum class Parsed { Number, NotANumber, OutOfRange };

/** Parse a whole word as a double (locale-independent, unlike strtod). */
Parsed parseNumber(const std::string& word, double& value) {
  const char* begin = word.data();
  const char* end = begin + word.size();
  if (begin != end && *begin == '+') // from_chars refuses a leading '+', strtod accepts it
    ++begin;
  const auto result = std::from_chars(begin, end, value);
  if (result.ptr != end || begin == end)
    return Parsed::NotANumber;
  if (result.ec == std::errc::result_out_of_range)
    return Parsed::OutOfRange;
  return result.ec == std::errc() ? Parsed::Number : Parsed::NotANumber;
}

/** True if the whole word is one number (counts, frame times). */
bool isNumber(const std::string& word, double& value) {
  return parseNumber(word, value) == Parsed::Number;
}

std::string formatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

class Reader {
public:
  Reader(std::istream& in, const std::string& name, const BVHReadParameters& params)
      : lex_(in, name), params_(params) {
    motion_.source = name;
  }

  Motion read() {
    expectWord("HIERARCHY", "the file does not start with HIERARCHY");
    const std::string root = lex_.next();
    if (root != "ROOT")
      lex_.fail(root.empty() ? "the hierarchy ends before its ROOT"
                             : "expected ROOT, found '" + root + "'");
    readJoint(-1, 1);
    std::string word = lex_.next();
    if (word == "ROOT")
      lex_.fail("a second ROOT: only one skeleton per file is supported");
    if (word != "MOTION")
      lex_.fail(word.empty() ? "the file ends after the hierarchy: no MOTION block"
                             : "expected MOTION after the hierarchy, found '" + word + "'");
    if (motion_.skeleton.channel_count == 0)
      lex_.fail("the hierarchy declares no channels: there is nothing to animate");
    readMotion();
    return std::move(motion_);
  }

private:
  void expectWord(const std::string& want, const std::string& message) {
    const std::string word = lex_.next();
    if (word != want)
      lex_.fail(word.empty() ? message + " (the file ends here)"
                             : message + " (found '" + word + "')");
  }

  /** A number of the hierarchy, checked for being one, finite and within the limit. */
  float hierarchyNumber(const std::string& what) {
    const std::string word = lex_.next();
    if (word.empty())
      lex_.fail("the hierarchy ends inside " + what);
    return static_cast<float>(checkedNumber(word, [&] { return what; }));
  }

  /** A value of the file: a number, finite, within the limit; else the error names what()
   * (built only then: a clip has millions of numbers). */
  template <typename What>
  double checkedNumber(const std::string& word, const What& what) const {
    double v = 0.0;
    const Parsed parsed = parseNumber(word, v);
    if (parsed == Parsed::NotANumber)
      lex_.fail(what() + ": '" + word + "' is not a number");
    const std::string limit =
        "beyond the limit of " + formatNumber(params_.max_abs_value) + " (corrupt data?)";
    if (parsed == Parsed::OutOfRange)
      lex_.fail(what() + " '" + word + "' is " + limit);
    if (!std::isfinite(v))
      lex_.fail(what() + " is not finite (" + word + ")");
    if (std::abs(v) > params_.max_abs_value)
      lex_.fail(what() + " is " + formatNumber(v) + ", " + limit);
    return v;
  }

  Eigen::Vector3f readOffset(const std::string& owner) {
    expectWord("OFFSET", owner + ": expected OFFSET");
    Eigen::Vector3f offset;
    for (int k = 0; k < 3; ++k)
      offset[k] = hierarchyNumber(owner + " OFFSET");
    return offset;
  }

  void readChannels(Joint& joint) {
    expectWord("CHANNELS", "joint '" + joint.name + "': expected CHANNELS");
    const std::string count_word = lex_.next();
    double count;
    if (count_word.empty())
      lex_.fail("the hierarchy ends inside the CHANNELS of joint '" + joint.name + "'");
    if (!isNumber(count_word, count) || count != std::floor(count) || count < 0 || count > 6)
      lex_.fail("joint '" + joint.name + "': the channel count must be a whole number 0..6, not '" +
                count_word + "'");
    static const char* const names[] = {"Xposition", "Yposition", "Zposition",
                                        "Xrotation", "Yrotation", "Zrotation"};
    for (int i = 0; i < static_cast<int>(count); ++i) {
      const std::string word = lex_.next();
      if (word.empty())
        lex_.fail("the hierarchy ends inside the CHANNELS of joint '" + joint.name + "'");
      const auto found = std::find(std::begin(names), std::end(names), word);
      if (found == std::end(names))
        lex_.fail("joint '" + joint.name + "': unknown channel '" + word +
                  "' (BVH has Xposition Yposition Zposition Xrotation Yrotation Zrotation)");
      const Channel channel = static_cast<Channel>(found - std::begin(names));
      if (std::find(joint.channels.begin(), joint.channels.end(), channel) != joint.channels.end())
        lex_.fail("joint '" + joint.name + "': channel '" + word + "' appears twice");
      joint.channels.push_back(channel);
    }
    joint.first_channel = motion_.skeleton.channel_count;
    motion_.skeleton.channel_count += joint.channels.size();
  }

  /** After ROOT or JOINT: name, '{', OFFSET, CHANNELS, then children and End Sites, '}'. */
  void readJoint(int parent, std::size_t depth) {
    if (depth > params_.max_depth)
      lex_.fail("joints nest deeper than " + std::to_string(params_.max_depth));
    Joint joint;
    joint.parent = parent;
    joint.line = lex_.line();
    joint.name = lex_.restOfLine();
    // "JOINT name {" on one line is common enough to accept.
    const bool brace_read =
        joint.name.size() >= 2 && joint.name.compare(joint.name.size() - 2, 2, " {") == 0;
    if (brace_read)
      joint.name.resize(joint.name.size() - 2);
    if (joint.name.empty() || joint.name == "{")
      lex_.fail("a joint without a name");
    if (motion_.skeleton.find(joint.name) >= 0)
      lex_.fail("joint name '" + joint.name + "' is used twice");
    if (!brace_read)
      expectWord("{", "joint '" + joint.name + "': expected '{'");
    joint.offset = readOffset("joint '" + joint.name + "'");
    readChannels(joint);
    const int index = static_cast<int>(motion_.skeleton.joints.size());
    if (parent >= 0)
      motion_.skeleton.joints[parent].children.push_back(index);
    motion_.skeleton.joints.push_back(joint);
    for (;;) {
      const std::string word = lex_.next();
      if (word.empty())
        lex_.fail("the hierarchy ends inside joint '" + joint.name + "' (a '}' is missing)");
      if (word == "}")
        break;
      if (word == "JOINT") {
        readJoint(index, depth + 1);
      } else if (word == "End") {
        expectWord("Site", "joint '" + joint.name + "': expected 'End Site'");
        if (motion_.skeleton.joints[index].has_end_site)
          lex_.fail("joint '" + joint.name + "' has two End Sites");
        expectWord("{", "End Site of '" + joint.name + "': expected '{'");
        const Eigen::Vector3f end = readOffset("End Site of '" + joint.name + "'");
        expectWord("}", "End Site of '" + joint.name + "': expected '}'");
        motion_.skeleton.joints[index].has_end_site = true;
        motion_.skeleton.joints[index].end_site = end;
      } else {
        lex_.fail("joint '" + joint.name + "': expected JOINT, End Site or '}', found '" + word +
                  "'");
      }
    }
    const Joint& done = motion_.skeleton.joints[index];
    if (done.children.empty() && !done.has_end_site)
      lex_.failAt(done.line,
                  "joint '" + done.name +
                      "' has neither child joints nor an End Site (where does its bone end?)");
  }

  void readMotion() {
    const std::string frames_word = lex_.next();
    std::string count_word;
    if (frames_word == "Frames:")
      count_word = lex_.next();
    else if (frames_word.rfind("Frames:", 0) == 0) // "Frames:42"
      count_word = frames_word.substr(7);
    else
      lex_.fail(frames_word.empty()
                    ? "the MOTION block ends before 'Frames:'"
                    : "expected 'Frames:' after MOTION, found '" + frames_word + "'");
    double count;
    if (count_word.empty())
      lex_.fail("the MOTION block ends before the frame count");
    if (!isNumber(count_word, count) || !std::isfinite(count) || count < 0 ||
        count != std::floor(count) || count > 1e12)
      lex_.fail("the frame count must be a whole number >= 0, not '" + count_word + "'");
    const auto declared = static_cast<std::size_t>(count);
    const std::string frame_word = lex_.next();
    const std::string time_word = lex_.next();
    if (frame_word.empty() || time_word.empty())
      lex_.fail("the MOTION block ends before 'Frame Time:'");
    if (frame_word != "Frame" || time_word != "Time:")
      lex_.fail("expected 'Frame Time:', found '" + frame_word + " " + time_word + "'");
    const std::string time_value = lex_.next();
    double time;
    if (time_value.empty())
      lex_.fail("the MOTION block ends before the frame time");
    if (!isNumber(time_value, time) || !std::isfinite(time) || !(time > 0) || time > 3600)
      lex_.fail("the frame time must be a number of seconds in (0, 3600], not '" + time_value +
                "'");
    motion_.frame_time = time;
    if (!lex_.restOfLine().empty())
      lex_.fail("unexpected words after the frame time");

    const Skeleton& skeleton = motion_.skeleton;
    const std::size_t n = skeleton.channel_count;
    // Which joint and channel a column is, for messages.
    std::vector<std::pair<int, Channel>> column(n);
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
      for (std::size_t c = 0; c < skeleton.joints[j].channels.size(); ++c)
        column[skeleton.joints[j].first_channel + c] = {static_cast<int>(j),
                                                        skeleton.joints[j].channels[c]};
    std::string text;
    std::size_t frames = 0;
    std::vector<std::string> words;
    while (lex_.nextRawLine(text)) {
      std::istringstream line(text);
      words.clear();
      for (std::string w; line >> w;)
        words.push_back(w);
      if (words.empty())
        continue; // blank lines carry no frame
      if (frames == declared) {
        ++motion_.surplus_lines;
        continue;
      }
      if (words.size() != n)
        lex_.fail("frame " + std::to_string(frames) + " has " + std::to_string(words.size()) +
                  " numbers; the hierarchy's " + "channels need " + std::to_string(n));
      for (std::size_t k = 0; k < n; ++k) {
        const auto what = [&] {
          return "frame " + std::to_string(frames) + ", " + skeleton.joints[column[k].first].name +
                 " " + channelName(column[k].second);
        };
        motion_.values.push_back(static_cast<float>(checkedNumber(words[k], what)));
      }
      ++frames;
    }
    if (frames < declared)
      lex_.fail("the file declares " + std::to_string(declared) + " frames but holds " +
                std::to_string(frames) + " (truncated motion block?)");
    if (motion_.surplus_lines > 0)
      PCL_WARN("[pcl::ibs::readBVH] '%s': %zu line(s) after the %zu declared frames ignored\n",
               motion_.source.c_str(), motion_.surplus_lines, declared);
  }

  Lexer lex_;
  BVHReadParameters params_;
  Motion motion_;
};

} // namespace

Motion parseBVH(std::istream& in, const std::string& name, const BVHReadParameters& params) {
  return Reader(in, name, params).read();
}

Motion readBVH(const std::string& path, const BVHReadParameters& params) {
  std::ifstream in(path);
  if (!in)
    throw BVHError("'" + path + "': cannot open the file");
  return parseBVH(in, path, params);
}

} // namespace ibs
} // namespace pcl
