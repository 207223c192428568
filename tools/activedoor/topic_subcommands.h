// The subcommands of `activedoor topic`, after argument parsing (topic_command.cc).
#pragma once

#include <atomic>
#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

namespace activedoor::tools {

struct TopicArgs {
  int domain = 42;
  std::string topic;  // echo, hz, info, pub
  // list: the longest discovery may take to settle; the others: time to find the topic (and,
  // pub, for its readers to match).
  std::chrono::milliseconds wait{5000};
  long count = 0;     // echo, hz: stop after this many samples; pub: write this many; 0: run on
  long window = 100;  // hz: intervals the statistics cover, per writer
  std::vector<std::string> fields;  // pub: YAML mappings or field=value pairs
  std::string type;                 // pub: the topic type, when no endpoint shows it yet
  double rate = 0;                  // pub: samples per second; 0: one sample (or 1 Hz)
};

// Set by SIGINT while echo, hz or pub runs.
extern std::atomic<bool> topic_interrupted;

int TopicList(const TopicArgs& args, std::ostream& out, std::ostream& err);
int TopicEcho(const TopicArgs& args, std::ostream& out, std::ostream& err);
int TopicHz(const TopicArgs& args, std::ostream& out, std::ostream& err);
int TopicInfo(const TopicArgs& args, std::ostream& out, std::ostream& err);
int TopicPub(const TopicArgs& args, std::ostream& out, std::ostream& err);

}  // namespace activedoor::tools
