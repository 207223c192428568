#include "topic_command.h"

#include <charconv>
#include <csignal>
#include <cstdlib>
#include <ostream>

#include "topic_subcommands.h"

namespace activedoor::tools {

std::atomic<bool> topic_interrupted{false};

namespace {

constexpr const char* kUsage =
    "usage: activedoor topic list [--wait S] | echo <topic> [--count N] [--wait S] | "
    "hz <topic> [--window N] [--count N] [--wait S] | info <topic> [--wait S] | "
    "pub <topic> '{field: value, ...}' | field=value ... [--rate HZ] [--count N] [--type T] "
    "[--wait S]  [--domain N]";

int Usage(std::ostream& err, const std::string& why) {
  err << "activedoor topic: " << why << "\n" << kUsage << "\n";
  return 2;
}

bool ParseLong(const std::string& text, long min, long& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && value >= min;
}

bool ParseSeconds(const std::string& text, std::chrono::milliseconds& value) {
  char* end = nullptr;
  const double s = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(s >= 0) || s > 86400) return false;
  value = std::chrono::milliseconds(static_cast<long>(s * 1000));
  return true;
}

bool ParseRate(const std::string& text, double& value) {
  char* end = nullptr;
  const double hz = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(hz > 0) || hz > 10000) return false;
  value = hz;
  return true;
}

// Installs a SIGINT handler for the lifetime of the object, restoring the previous one.
class InterruptScope {
 public:
  InterruptScope() {
    topic_interrupted = false;
    previous_ = std::signal(SIGINT, [](int) { topic_interrupted = true; });
  }
  ~InterruptScope() { std::signal(SIGINT, previous_); }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*previous_)(int);
};

}  // namespace

int TopicCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) return Usage(err, "missing subcommand");
  const std::string& sub = args[0];
  if (sub == "-h" || sub == "--help" || sub == "help") {
    out << kUsage << "\n";
    return 0;
  }
  const bool takes_topic = sub == "echo" || sub == "hz" || sub == "info" || sub == "pub";
  if (!takes_topic && sub != "list") return Usage(err, "unknown subcommand '" + sub + "'");

  TopicArgs a;
  if (const char* env = std::getenv("ACTIVEDOOR_DOMAIN")) {
    long d = 0;
    if (!ParseLong(env, 0, d) || d > 232) {
      return Usage(err, std::string("ACTIVEDOOR_DOMAIN='") + env + "' is not a domain id 0..232");
    }
    a.domain = static_cast<int>(d);
  }
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word.rfind("--", 0) != 0) {
      if (sub == "pub" && !a.topic.empty()) {
        a.fields.push_back(word);
      } else if (!takes_topic || !a.topic.empty()) {
        return Usage(err, "unexpected argument '" + word + "'");
      } else {
        a.topic = word;
      }
      continue;
    }
    if (i + 1 == args.size()) return Usage(err, word + " needs a value");
    const std::string& value = args[++i];
    long n = 0;
    if (word == "--domain") {
      if (!ParseLong(value, 0, n) || n > 232) {
        return Usage(err, "--domain '" + value + "' is not 0..232");
      }
      a.domain = static_cast<int>(n);
    } else if (word == "--wait") {
      if (!ParseSeconds(value, a.wait)) {
        return Usage(err, "--wait '" + value + "' is not seconds >= 0");
      }
    } else if (word == "--count" && (sub == "echo" || sub == "hz" || sub == "pub")) {
      if (!ParseLong(value, 1, a.count)) return Usage(err, "--count '" + value + "' is not >= 1");
    } else if (word == "--window" && sub == "hz") {
      if (!ParseLong(value, 2, a.window)) return Usage(err, "--window '" + value + "' is not >= 2");
    } else if (word == "--rate" && sub == "pub") {
      if (!ParseRate(value, a.rate))
        return Usage(err, "--rate '" + value + "' is not 0 < Hz <= 10000");
    } else if (word == "--type" && sub == "pub") {
      a.type = value;
    } else {
      return Usage(err, "unknown option '" + word + "' for " + sub);
    }
  }
  if (takes_topic && a.topic.empty()) return Usage(err, sub + " needs a topic name");

  if (sub == "list") return TopicList(a, out, err);
  if (sub == "info") return TopicInfo(a, out, err);
  InterruptScope interrupt;
  if (sub == "pub") return TopicPub(a, out, err);
  return sub == "echo" ? TopicEcho(a, out, err) : TopicHz(a, out, err);
}

}  // namespace activedoor::tools
