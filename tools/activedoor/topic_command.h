// `activedoor topic ...`: inspect a running system over DDS (Fast DDS) from the command line.
//   list [--wait S]                        topics with type and writer/reader counts, once
//                                          discovery has settled (at most S s, default 5)
//   echo <topic> [--count N] [--wait S]    print samples, typed, separated by ---
//   hz <topic> [--window N] [--count N] [--wait S]   rate and intervals of live samples
//   info <topic> [--wait S]                endpoints, owners, QoS, partitions, and why pairs
//                                          do not match
//   pub <topic> <fields>... [--rate HZ] [--count N] [--type T] [--wait S]
//                                          write samples built from YAML or field=value
// Every subcommand takes --domain N (else $ACTIVEDOOR_DOMAIN, else 42). The participant takes
// the ECUs' discovery configuration (Fast DDS XML profiles, ROS_DISCOVERY_SERVER).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace activedoor::tools {

// `args` are the words after `activedoor topic`. Returns the exit code: 0 success, 1 runtime
// failure (e.g. the topic was not found), 2 usage error (a usage line goes to `err`) or, for
// pub, a field that does not fit the IDL (one line naming the field, the value and why).
int TopicCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace activedoor::tools
