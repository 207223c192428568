#include "activedoor/runtime/clock_sync.h"

#include <algorithm>
#include <set>

#include "activedoor/msg/introspection.h"
#include "activedoor/msg/sim_clock.h"
#include "activedoor/runtime/qos.h"

namespace activedoor::runtime {
namespace {

using std::chrono::milliseconds;
using WallClock = std::chrono::steady_clock;

constexpr milliseconds kPoll{250};

// Best effort: a reliable writer's heartbeats and acknowledgements would double the packets of
// every instant. A lost tick or report (loopback drops only when a socket buffer is full) is
// recovered by the leader sending the tick again; a follower answers a repeated tick with its
// report again instead of running the instant twice.
QosProfile ClockQos() {
  return {"sim_clock", Reliability::kBestEffort, Durability::kVolatile, 64, Duration{0},
          Duration{0}};
}

// A reader of the clock's topics: every sample becomes a clock message of the loop.
template <class T>
class ClockInput final : private ReaderListener {
 public:
  using Handler = std::function<void(const T&)>;
  ClockInput(SharedClockLoop& loop, Handler handler) : loop_(loop), handler_(std::move(handler)) {}

  Status Bind(Transport& inner, const char* topic, const std::string& owner) {
    auto reader = inner.CreateReader({topic, &TopicTypeOf<T>(), ClockQos(), owner, {}}, *this);
    if (!reader) return Error{reader.message()};
    reader_ = std::move(*reader);
    return {};
  }
  void Unbind() { reader_.reset(); }

 private:
  void OnSample(const void* sample) override {
    loop_.PostClockMessage([this, copy = *static_cast<const T*>(sample)] { handler_(copy); });
  }
  void OnDeadlineMissed(std::uint32_t) override {}
  void OnLivelinessChanged(int, bool) override {}

  SharedClockLoop& loop_;
  Handler handler_;
  std::unique_ptr<ReaderPort> reader_;
};

template <class T>
Expected<std::unique_ptr<WriterPort>> ClockOutput(Transport& inner, const char* topic,
                                                  const std::string& owner) {
  return inner.CreateWriter({topic, &TopicTypeOf<T>(), ClockQos(), owner, {}});
}

std::vector<EndpointMatch> FromMessage(const std::vector<msg::ClockEndpoint>& endpoints) {
  std::vector<EndpointMatch> out;
  for (const msg::ClockEndpoint& e : endpoints) {
    out.push_back({e.topic().to_string(), e.is_reader(),
                   e.reliable() ? Reliability::kReliable : Reliability::kBestEffort,
                   e.transient_local() ? Durability::kTransientLocal : Durability::kVolatile,
                   static_cast<int>(e.matched())});
  }
  return out;
}

std::vector<msg::ClockEndpoint> ToMessage(const std::vector<EndpointMatch>& endpoints) {
  std::vector<msg::ClockEndpoint> out;
  for (const EndpointMatch& e : endpoints) {
    msg::ClockEndpoint m;
    m.topic(e.topic);
    m.is_reader(e.is_reader);
    m.reliable(e.reliability == Reliability::kReliable);
    m.transient_local(e.durability == Durability::kTransientLocal);
    m.matched(static_cast<std::uint32_t>(std::max(e.matched, 0)));
    out.push_back(std::move(m));
  }
  return out;
}

QosProfile ProfileOf(const EndpointMatch& e) {
  QosProfile p;
  p.reliability = e.reliability;
  p.durability = e.durability;
  return p;
}

}  // namespace

std::vector<std::string> UnmatchedEndpoints(const std::vector<EndpointMatch>& all) {
  std::vector<std::string> missing;
  for (const EndpointMatch& e : all) {
    int expected = 0;
    for (const EndpointMatch& o : all) {
      if (o.topic != e.topic || o.is_reader == e.is_reader) continue;
      const EndpointMatch& writer = e.is_reader ? o : e;
      const EndpointMatch& reader = e.is_reader ? e : o;
      if (IncompatiblePolicies(ProfileOf(writer), ProfileOf(reader)).empty()) ++expected;
    }
    if (e.matched < expected) {
      missing.push_back(e.topic + " (" + (e.is_reader ? "reader" : "writer") + ", " +
                        std::to_string(e.matched) + " of " + std::to_string(expected) +
                        " matched)");
    }
  }
  return missing;
}

// ---------------------------------------------------------------------------------------------

struct ClockLeader::Impl {
  struct Follower {
    bool joined = false;
    std::vector<EndpointMatch> endpoints;
    bool reported = false;  // the current instant
    std::optional<Time> next_due;
  };

  SharedClockLoop& loop;
  Transport& inner;
  std::string door;
  std::map<std::string, Follower> followers;
  std::unique_ptr<WriterPort> ticks;
  ClockInput<msg::ClockReport> reports;
  std::uint64_t step = 0;
  std::uint32_t sequence = 0;
  ClockStatistics stats;

  Impl(SharedClockLoop& l, Transport& t, std::string d)
      : loop(l),
        inner(t),
        door(std::move(d)),
        reports(l, [this](const msg::ClockReport& r) { OnReport(r); }) {}

  void OnReport(const msg::ClockReport& r) {
    auto it = followers.find(r.ecu().to_string());
    if (it == followers.end()) return;  // not one of ours (another run on the domain)
    Follower& f = it->second;
    if (r.step() == 0) {
      f.joined = true;
      f.endpoints = FromMessage(r.endpoints());
      return;
    }
    if (r.step() != step) return;
    f.reported = true;
    f.next_due = r.next_due_ns() < 0 ? std::nullopt : std::optional<Time>(Time(r.next_due_ns()));
  }

  void Publish(msg::ClockTickKind kind, Time t) {
    msg::ClockTick tick;
    tick.header().door(door);
    tick.header().stamp_ns(static_cast<std::uint64_t>(std::max<std::int64_t>(t.count(), 0)));
    tick.header().sequence_number(++sequence);
    tick.kind(kind);
    tick.step(step);
    tick.time_ns(t.count());
    (void)ticks->Write(&tick);
  }

  std::string Missing(bool joined) const {
    std::string names;
    for (const auto& [name, f] : followers) {
      if (joined ? !f.joined : !f.reported) names += (names.empty() ? "" : ", ") + name;
    }
    return names;
  }
};

Expected<std::unique_ptr<ClockLeader>> ClockLeader::Create(SharedClockLoop& loop, Transport& inner,
                                                           std::string door,
                                                           std::vector<std::string> followers) {
  auto impl = std::make_unique<Impl>(loop, inner, std::move(door));
  for (std::string& name : followers) {
    if (!impl->followers.emplace(std::move(name), Impl::Follower{}).second) {
      return Error{"two ECUs of the simulated clock share one name"};
    }
  }
  auto ticks = ClockOutput<msg::ClockTick>(inner, kClockTopic, "clock/leader");
  if (!ticks) return Error{ticks.message()};
  impl->ticks = std::move(*ticks);
  if (Status s = impl->reports.Bind(inner, kClockReportTopic, "clock/leader"); !s) {
    return Error{s.message()};
  }
  return std::unique_ptr<ClockLeader>(new ClockLeader(std::move(impl)));
}

ClockLeader::ClockLeader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ClockLeader::~ClockLeader() { impl_->reports.Unbind(); }

const ClockStatistics& ClockLeader::statistics() const { return impl_->stats; }

Status ClockLeader::WaitForFollowers(milliseconds wall_limit, const std::function<bool()>& alive) {
  Impl& m = *impl_;
  const auto give_up = WallClock::now() + wall_limit;
  std::vector<std::string> unmatched{"no endpoint list yet"};
  while (true) {
    m.loop.NextClockMessage(kPoll);
    if (m.Missing(true).empty()) {
      std::vector<EndpointMatch> all = m.inner.Endpoints();
      for (const auto& [name, f] : m.followers) {
        all.insert(all.end(), f.endpoints.begin(), f.endpoints.end());
      }
      unmatched = UnmatchedEndpoints(all);
      if (unmatched.empty()) return {};
    }
    if (!alive()) return Error{"an ECU process stopped before the simulated clock started"};
    if (WallClock::now() > give_up) {
      const std::string missing = m.Missing(true);
      if (!missing.empty()) return Error{"ECUs never joined the simulated clock: " + missing};
      return Error{
          "DDS discovery did not complete before the simulated clock: " + unmatched[0] +
          (unmatched.size() > 1 ? " and " + std::to_string(unmatched.size() - 1) + " more" : "")};
    }
  }
}

Status ClockLeader::RunUntil(Time end, const std::function<bool()>& alive) {
  Impl& m = *impl_;
  constexpr milliseconds kSilenceLimit{60'000};
  while (true) {
    std::optional<Time> next = m.loop.next_due();
    for (const auto& [name, f] : m.followers) {
      if (f.next_due && (!next || *f.next_due < *next)) next = f.next_due;
    }
    if (!next || *next > end) return {};
    const Time t = std::max(*next, m.loop.clock().Now());
    ++m.step;
    ++m.stats.instants;
    // What the followers wrote at the previous instant is delivered here first.
    m.loop.RunInstant(t);
    for (auto& [name, f] : m.followers) f.reported = false;
    m.Publish(msg::CLOCK_TICK_RUN, t);
    const auto sent = WallClock::now();
    while (!m.Missing(false).empty()) {
      if (m.loop.NextClockMessage(kPoll)) continue;
      m.Publish(msg::CLOCK_TICK_RUN, t);  // lost on the way, or just slow: the same tick again
      if (!alive()) {
        return Error{"an ECU process stopped at t = " + std::to_string(ToSeconds(t)) + " s"};
      }
      if (WallClock::now() - sent > kSilenceLimit) {
        return Error{"no report from " + m.Missing(false) +
                     " for 60 s at t = " + std::to_string(ToSeconds(t)) + " s"};
      }
    }
  }
}

void ClockLeader::Finish() { impl_->Publish(msg::CLOCK_TICK_FINISH, impl_->loop.clock().Now()); }

// ---------------------------------------------------------------------------------------------

struct ClockFollower::Impl {
  SharedClockLoop& loop;
  Transport& inner;
  std::string ecu;
  std::string door;
  std::unique_ptr<WriterPort> reports;
  ClockInput<msg::ClockTick> ticks;
  std::uint32_t sequence = 0;
  bool started = false;
  bool finished = false;
  std::uint64_t last_step = 0;

  Impl(SharedClockLoop& l, Transport& t, std::string e, std::string d)
      : loop(l),
        inner(t),
        ecu(std::move(e)),
        door(std::move(d)),
        ticks(l, [this](const msg::ClockTick& k) { OnTick(k); }) {}

  void Report(std::uint64_t step) {
    msg::ClockReport r;
    r.header().door(door);
    r.header().stamp_ns(static_cast<std::uint64_t>(loop.clock().Now().count()));
    r.header().sequence_number(++sequence);
    r.ecu(ecu);
    r.step(step);
    const std::optional<Time> due = loop.next_due();
    r.next_due_ns(due ? due->count() : -1);
    if (step == 0) r.endpoints(ToMessage(inner.Endpoints()));
    (void)reports->Write(&r);
  }

  void OnTick(const msg::ClockTick& tick) {
    if (tick.kind() == msg::CLOCK_TICK_FINISH) {
      finished = true;
      return;
    }
    started = true;
    if (tick.step() != last_step) {  // not a repeated tick
      last_step = tick.step();
      loop.RunInstant(Time(tick.time_ns()));
    }
    Report(tick.step());
  }
};

Expected<std::unique_ptr<ClockFollower>> ClockFollower::Create(SharedClockLoop& loop,
                                                               Transport& inner, std::string ecu,
                                                               std::string door) {
  auto impl = std::make_unique<Impl>(loop, inner, ecu, std::move(door));
  const std::string owner = ecu + "/clock";
  auto reports = ClockOutput<msg::ClockReport>(inner, kClockReportTopic, owner);
  if (!reports) return Error{reports.message()};
  impl->reports = std::move(*reports);
  if (Status s = impl->ticks.Bind(inner, kClockTopic, owner); !s) return Error{s.message()};
  return std::unique_ptr<ClockFollower>(new ClockFollower(std::move(impl)));
}

ClockFollower::ClockFollower(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ClockFollower::~ClockFollower() { impl_->ticks.Unbind(); }

void ClockFollower::Stop() {
  impl_->loop.PostClockMessage([impl = impl_.get()] { impl->finished = true; });
}

Status ClockFollower::Run(milliseconds leader_silence) {
  Impl& m = *impl_;
  auto last_tick = WallClock::now();
  while (!m.finished) {
    if (m.loop.NextClockMessage(kPoll)) {
      last_tick = WallClock::now();
      continue;
    }
    if (!m.started) {
      m.Report(0);  // hello, until the leader starts the clock
    } else if (WallClock::now() - last_tick > leader_silence) {
      return Error{"no tick of the simulated clock for " +
                   std::to_string(leader_silence.count() / 1000) + " s: the world is gone"};
    }
  }
  return {};
}

}  // namespace activedoor::runtime
