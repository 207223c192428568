// The protocol of the shared simulated clock (shared_clock.h) over the topics `sim_clock`
// (ClockTick, leader -> followers) and `sim_clock_report` (ClockReport, followers -> leader),
// both on the transport under the ClockedTransport, so they are neither counted nor relaxed.
//
//   follower: hello (step 0) with its endpoints, every 250 ms until the first tick
//   leader:   waits for every expected follower and for complete matching of all endpoints
//   leader:   for each instant t (the earliest timer of any process): RunInstant(t), then
//             tick(t) -> every follower runs RunInstant(t) and reports, with its next timer
//   So a sample written at instant t is delivered at the next instant of the run, in every
//   process: one control period of transport latency, always the same.
//   leader:   FINISH when the run is over
//
// Wall-clock limits exist only to turn a lost process into an error instead of a hang.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "activedoor/runtime/result.h"
#include "activedoor/runtime/shared_clock.h"

namespace activedoor::runtime {

inline constexpr const char* kClockTopic = "sim_clock";
inline constexpr const char* kClockReportTopic = "sim_clock_report";
// The DDS participant lease of processes on the shared clock: a process that dies stops the
// clock anyway, and a guest that stalls for seconds on a loaded host must not be dropped by its
// peers meanwhile (its samples would be lost, and the run would no longer repeat).
inline constexpr Duration kSimulatedClockLease = std::chrono::seconds(60);

struct ClockStatistics {
  std::uint64_t instants = 0;
};

class ClockLeader {
 public:
  // `followers`: the ECU names that must join. `alive` is asked while waiting; false (a
  // follower process exited) ends the wait with an error.
  static Expected<std::unique_ptr<ClockLeader>> Create(SharedClockLoop& loop, Transport& inner,
                                                       std::string door,
                                                       std::vector<std::string> followers);
  ~ClockLeader();

  Status WaitForFollowers(std::chrono::milliseconds wall_limit, const std::function<bool()>& alive);
  // Runs instants until the next one would be later than `end`.
  Status RunUntil(Time end, const std::function<bool()>& alive);
  // Tells every follower the run is over.
  void Finish();
  const ClockStatistics& statistics() const;

 private:
  struct Impl;
  explicit ClockLeader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class ClockFollower {
 public:
  static Expected<std::unique_ptr<ClockFollower>> Create(SharedClockLoop& loop, Transport& inner,
                                                         std::string ecu, std::string door);
  ~ClockFollower();

  // Follows the leader until it says FINISH (Ok), Stop() is called (Ok), or no tick came for
  // `leader_silence` of wall time once the clock has started (error).
  Status Run(std::chrono::milliseconds leader_silence);
  // Thread-safe: makes Run return.
  void Stop();

 private:
  struct Impl;
  explicit ClockFollower(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The endpoints in `all` that have matched fewer peers than `all` holds for them (same topic,
// the other kind, compatible reliability and durability): "topic (reader, 0 of 2 matched)".
// Empty when discovery is complete.
std::vector<std::string> UnmatchedEndpoints(const std::vector<EndpointMatch>& all);

}  // namespace activedoor::runtime
