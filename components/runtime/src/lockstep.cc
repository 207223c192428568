#include "activedoor/runtime/lockstep.h"

#include <algorithm>

namespace activedoor::runtime {

EventLoop::TaskId LockstepLoop::ScheduleAt(Time when, std::function<void()> task) {
  return tasks_.Add(std::max(when, clock_.Now()), std::move(task));
}

void LockstepLoop::Cancel(TaskId id) { tasks_.Cancel(id); }

void LockstepLoop::RunUntil(Time end) {
  while (auto task = tasks_.PopDue(end)) {
    clock_.AdvanceTo(task->when);
    ++tasks_run_;
    task->run();
  }
  clock_.AdvanceTo(std::max(end, clock_.Now()));
}

struct LockstepTransport::WriterState {
  TopicSpec spec;
  std::deque<std::shared_ptr<void>> history;  // kept for transient-local late joiners
  bool silenced = false;
};

struct LockstepTransport::ReaderState {
  int id;
  TopicSpec spec;
  ReaderListener* listener;
  int alive_writers = 0;
  bool seen_sample = false;
  Time last_sample{0};
  std::uint32_t deadline_misses = 0;
  EventLoop::TaskId deadline_task = 0;
};

class LockstepTransport::Writer final : public WriterPort {
 public:
  Writer(LockstepTransport& t, int id) : transport_(t), id_(id) {}
  ~Writer() override { transport_.RemoveWriter(id_); }
  Status Write(const void* sample) override {
    transport_.Write(*transport_.writers_.at(id_), sample);
    return {};
  }

 private:
  LockstepTransport& transport_;
  int id_;
};

class LockstepTransport::Reader final : public ReaderPort {
 public:
  Reader(LockstepTransport& t, int id) : transport_(t), id_(id) {}
  ~Reader() override { transport_.RemoveReader(id_); }

 private:
  LockstepTransport& transport_;
  int id_;
};

LockstepTransport::LockstepTransport(LockstepLoop& loop) : loop_(loop) {}
LockstepTransport::~LockstepTransport() = default;

bool LockstepTransport::Matches(const WriterState& w, const ReaderState& r) {
  return w.spec.topic == r.spec.topic && IncompatiblePolicies(w.spec.qos, r.spec.qos).empty();
}

Status LockstepTransport::CheckType(const TopicSpec& spec) {
  if (spec.type == nullptr) return Error{"lockstep: topic '" + spec.topic + "' has no type"};
  auto [it, inserted] = topic_types_.emplace(spec.topic, spec.type);
  if (!inserted && it->second != spec.type) {
    return Error{"lockstep: topic '" + spec.topic + "' is of type " +
                 std::string(it->second->name) + ", not " + std::string(spec.type->name)};
  }
  return {};
}

Expected<std::unique_ptr<WriterPort>> LockstepTransport::CreateWriter(const TopicSpec& spec) {
  if (Status s = CheckType(spec); !s) return Error{s.message()};
  const int id = next_id_++;
  auto& writer = writers_[id];
  writer = std::make_unique<WriterState>(WriterState{spec, {}, false});
  for (auto& [rid, reader] : readers_) {
    if (Matches(*writer, *reader)) NotifyLiveliness(rid, +1, false);
  }
  return std::unique_ptr<WriterPort>(std::make_unique<Writer>(*this, id));
}

Expected<std::unique_ptr<ReaderPort>> LockstepTransport::CreateReader(const TopicSpec& spec,
                                                                      ReaderListener& listener) {
  if (Status s = CheckType(spec); !s) return Error{s.message()};
  const int id = next_id_++;
  auto& reader = readers_[id];
  reader = std::make_unique<ReaderState>(ReaderState{id, spec, &listener});
  for (auto& [wid, writer] : writers_) {
    if (writer->silenced || !Matches(*writer, *reader)) continue;
    NotifyLiveliness(id, +1, false);
    if (spec.qos.durability == Durability::kTransientLocal) {
      for (const auto& sample : writer->history) {
        loop_.ScheduleAt(loop_.clock().Now(), [this, id, sample] { Deliver(id, sample); });
      }
    }
  }
  return std::unique_ptr<ReaderPort>(std::make_unique<Reader>(*this, id));
}

void LockstepTransport::Write(WriterState& writer, const void* sample) {
  if (writer.silenced) return;
  if (tap_) tap_(writer.spec, sample);
  const TopicType* type = writer.spec.type;
  std::shared_ptr<void> copy(type->create(), SampleDeleter{type});
  type->copy(sample, copy.get());
  if (writer.spec.qos.durability == Durability::kTransientLocal) {
    writer.history.push_back(copy);
    while (writer.history.size() > static_cast<std::size_t>(writer.spec.qos.depth)) {
      writer.history.pop_front();
    }
  }
  for (auto& [rid, reader] : readers_) {
    if (!Matches(writer, *reader)) continue;
    loop_.ScheduleAt(loop_.clock().Now(), [this, id = rid, copy] { Deliver(id, copy); });
  }
}

void LockstepTransport::Deliver(int reader_id, const std::shared_ptr<void>& sample) {
  auto it = readers_.find(reader_id);
  if (it == readers_.end()) return;  // the reader went away before delivery
  ReaderState& reader = *it->second;
  // Another door's sample still reaches the listener (which counts it), but it neither starts
  // nor feeds the deadline watch of this reader's door.
  if (reader.spec.door.empty() || reader.spec.type->door(sample.get()) == reader.spec.door) {
    const bool first = !reader.seen_sample;
    reader.seen_sample = true;
    reader.last_sample = loop_.clock().Now();
    // As in DDS, the deadline is watched once the first sample has been seen.
    if (first && reader.spec.qos.deadline.count() > 0) ScheduleDeadlineCheck(reader);
  }
  reader.listener->OnSample(sample.get());
}

void LockstepTransport::ScheduleDeadlineCheck(ReaderState& reader) {
  const Duration deadline = reader.spec.qos.deadline;
  const Time due = std::max(reader.last_sample + deadline, loop_.clock().Now());
  const int id = reader.id;
  reader.deadline_task = loop_.ScheduleAt(due, [this, id, deadline] {
    auto it = readers_.find(id);
    if (it == readers_.end()) return;
    ReaderState& r = *it->second;
    const Time now = loop_.clock().Now();
    if (now - r.last_sample >= deadline) {
      r.last_sample = now;  // the next miss is one more whole period away
      r.listener->OnDeadlineMissed(++r.deadline_misses);
    }
    ScheduleDeadlineCheck(r);
  });
}

void LockstepTransport::NotifyLiveliness(int reader_id, int delta, bool lost) {
  auto it = readers_.find(reader_id);
  if (it == readers_.end()) return;
  it->second->alive_writers += delta;
  const int alive = it->second->alive_writers;
  loop_.ScheduleAt(loop_.clock().Now(), [this, reader_id, alive, lost] {
    auto r = readers_.find(reader_id);
    if (r != readers_.end()) r->second->listener->OnLivelinessChanged(alive, lost);
  });
}

void LockstepTransport::Silence(const std::string& owner) {
  for (auto& [wid, writer] : writers_) {
    if (writer->spec.owner != owner || writer->silenced) continue;
    writer->silenced = true;
    const Duration lease = writer->spec.qos.liveliness_lease;
    if (lease.count() == 0) continue;  // infinite lease: nobody can tell it is gone
    std::vector<int> matched;
    for (auto& [rid, reader] : readers_) {
      if (Matches(*writer, *reader)) matched.push_back(rid);
    }
    loop_.ScheduleAt(loop_.clock().Now() + lease, [this, matched] {
      for (int rid : matched) NotifyLiveliness(rid, -1, true);
    });
  }
}

void LockstepTransport::RemoveWriter(int id) {
  auto it = writers_.find(id);
  if (it == writers_.end()) return;
  if (!it->second->silenced) {
    for (auto& [rid, reader] : readers_) {
      if (Matches(*it->second, *reader)) NotifyLiveliness(rid, -1, false);
    }
  }
  writers_.erase(it);
}

void LockstepTransport::RemoveReader(int id) {
  auto it = readers_.find(id);
  if (it == readers_.end()) return;
  if (it->second->deadline_task != 0) loop_.Cancel(it->second->deadline_task);
  readers_.erase(it);
}

}  // namespace activedoor::runtime
