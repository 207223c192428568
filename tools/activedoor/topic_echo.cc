// `topic echo` and `topic hz`: both read a discovered topic; echo prints, hz times.
#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <map>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "topic_subcommands.h"
#include "topic_subscription.h"

namespace activedoor::tools {
namespace {

using Clock = std::chrono::steady_clock;

// Runs until `done()` (checked whenever `cv` is notified and every 100 ms) or SIGINT; calls
// `tick()` once a second.
template <class Done, class Tick>
void RunUntil(std::mutex& mutex, std::condition_variable& cv, Done done, Tick tick) {
  std::unique_lock lock(mutex);
  auto next_tick = Clock::now() + std::chrono::seconds(1);
  while (!done() && !topic_interrupted) {
    cv.wait_for(lock, std::chrono::milliseconds(100));
    if (Clock::now() >= next_tick) {
      tick();
      next_tick += std::chrono::seconds(1);
    }
  }
}

}  // namespace

int TopicEcho(const TopicArgs& args, std::ostream& out, std::ostream& err) {
  auto watcher = DiscoveryWatcher::Create(args.domain);
  if (!watcher) {
    err << "activedoor topic echo: " << watcher.message() << "\n";
    return 1;
  }
  std::mutex mutex;
  std::condition_variable cv;
  long printed = 0;
  auto subscription =
      TopicSubscription::Create(**watcher, args.topic, args.wait, {.history = true},
                                [&](const runtime::TopicType& type, const ReceivedSample& sample) {
                                  std::lock_guard lock(mutex);
                                  if (args.count > 0 && printed >= args.count) return;
                                  type.print(out, sample.data, 0);
                                  out << "---\n" << std::flush;
                                  ++printed;
                                  cv.notify_all();
                                });
  if (!subscription) {
    err << "activedoor topic echo: " << subscription.message() << "\n";
    return 1;
  }
  RunUntil(
      mutex, cv, [&] { return args.count > 0 && printed >= args.count; }, [] {});
  return 0;
}

namespace {

// The intervals between one writer's samples, on the writer's clock (source timestamps): the
// rate it publishes at, free of the jitter the network and this process's threads add.
struct WriterIntervals {
  std::chrono::nanoseconds last_written{0};
  Clock::time_point last_received{};
  std::deque<double> intervals;  // seconds, the newest `window`

  double Mean() const {
    double sum = 0;
    for (double d : intervals) sum += d;
    return sum / static_cast<double>(intervals.size());
  }
};

}  // namespace

// Only live samples count: the reader is volatile, so a transient-local writer does not replay
// its history to it (that burst arrives within microseconds and once showed a 3 Hz topic at
// 4771 Hz). Writers are timed apart, since their clocks differ and their samples interleave;
// the topic's rate is the sum of theirs.
int TopicHz(const TopicArgs& args, std::ostream& out, std::ostream& err) {
  auto watcher = DiscoveryWatcher::Create(args.domain);
  if (!watcher) {
    err << "activedoor topic hz: " << watcher.message() << "\n";
    return 1;
  }
  std::mutex mutex;
  std::condition_variable cv;
  long received = 0;
  std::map<std::string, WriterIntervals> writers;
  auto subscription = TopicSubscription::Create(
      **watcher, args.topic, args.wait, {.history = false},
      [&](const runtime::TopicType&, const ReceivedSample& sample) {
        const auto now = Clock::now();
        // Without a source timestamp, the reception instant is the best there is.
        const std::chrono::nanoseconds written =
            sample.source_time ? *sample.source_time : now.time_since_epoch();
        std::lock_guard lock(mutex);
        auto [it, first] = writers.try_emplace(sample.writer);
        WriterIntervals& w = it->second;
        if (!first && written >= w.last_written) {  // a clock stepped back: skip that interval
          w.intervals.push_back(std::chrono::duration<double>(written - w.last_written).count());
          if (static_cast<long>(w.intervals.size()) > args.window) w.intervals.pop_front();
        }
        w.last_written = written;
        w.last_received = now;
        ++received;
        cv.notify_all();
      });
  if (!subscription) {
    err << "activedoor topic hz: " << subscription.message() << "\n";
    return 1;
  }
  long reported = 0;
  auto report = [&](bool final) {
    const bool fresh = received > reported || final;
    reported = received;
    // A writer silent for three of its intervals (and a second) has left or stopped.
    const auto now = Clock::now();
    std::erase_if(writers, [&](const auto& kv) {
      const WriterIntervals& w = kv.second;
      const double silent = std::chrono::duration<double>(now - w.last_received).count();
      return !final && silent > std::max(1.0, w.intervals.empty() ? 0.0 : 3 * w.Mean());
    });
    std::vector<double> all;
    double rate = 0;
    int timed = 0;
    for (const auto& [id, w] : writers) {
      if (w.intervals.empty() || w.Mean() <= 0) continue;  // all stamps alike: no rate
      all.insert(all.end(), w.intervals.begin(), w.intervals.end());
      rate += 1.0 / w.Mean();
      ++timed;
    }
    if (all.empty() || !fresh) {
      out << "no new samples\n" << std::flush;
      return;
    }
    double sum = 0, sq = 0;
    for (double d : all) sum += d;
    const double n = static_cast<double>(all.size()), mean = sum / n;
    for (double d : all) sq += (d - mean) * (d - mean);
    const auto [min, max] = std::minmax_element(all.begin(), all.end());
    char line[240];
    std::snprintf(
        line, sizeof line,
        "average rate: %.3f Hz\n  min: %.6f s  max: %.6f s  std dev: %.6f s  window: %zu%s\n", rate,
        *min, *max, std::sqrt(sq / n), all.size(),
        timed > 1 ? ("  writers: " + std::to_string(timed)).c_str() : "");
    out << line << std::flush;
  };
  const bool counted = args.count > 0;
  RunUntil(
      mutex, cv, [&] { return counted && received >= args.count; }, [&] { report(false); });
  if (counted) {
    std::lock_guard lock(mutex);  // RunUntil released it; the callback may still run
    report(true);
  }
  return 0;
}

}  // namespace activedoor::tools
