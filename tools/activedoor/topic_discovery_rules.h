// Rules the topic subcommands apply to what discovery found, as plain functions of their
// inputs (no DDS), so they are tested on their own.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace activedoor::tools {

// When to stop watching discovery. A participant does not always answer a newcomer's
// announcement (measured: 4 of 14 times a running ECU was first heard of 0.3-2.5 s later, at
// its next periodic announcement), and endpoints follow their participant one by one, later
// still on a loaded machine or a large system. So the watch lasts at least one announcement
// period, and then until nothing has appeared, changed or left for `quiet`, or until `maximum`
// at the latest (and then the result may be partial).
struct DiscoverySettling {
  using Duration = std::chrono::milliseconds;
  enum class State { kWatching, kSettled, kTimedOut };

  // Fast DDS announces a participant every 3 s by default (the runtime keeps that), plus
  // the time a loaded machine takes to handle the announcement.
  Duration minimum{3500};
  Duration quiet{1000};  // longer than the gap between two endpoints of one participant
  Duration maximum{5000};

  // `elapsed`: since the watch began; `last_change`: when discovery last changed (since the
  // watch began), none if nothing was discovered yet. Nothing discovered at all keeps the
  // watch going until `maximum`: silence then means an empty domain, or one not reached.
  State At(Duration elapsed, std::optional<Duration> last_change) const;
  // How long to wait before asking At() again (0 when it is no longer kWatching).
  Duration NextCheck(Duration elapsed, std::optional<Duration> last_change) const;
};

// Whether a writer and a reader share a partition (DDS 1.4 2.2.3.13, as Fast DDS 2.9 applies
// it): an empty list is the default partition, which only a list holding "" shares; otherwise
// a name matches another when either is an fnmatch pattern that matches the other ("door_*"
// matches "door_front_left").
bool PartitionsMatch(const std::vector<std::string>& writer,
                     const std::vector<std::string>& reader);

// A partition list as text: 'a', 'b' or (default) for the empty list.
std::string PartitionsText(const std::vector<std::string>& partitions);

}  // namespace activedoor::tools
