#include "fastdds_qos.h"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "activedoor/runtime/fastdds_transport.h"

namespace activedoor::runtime::fastdds {
namespace dds = eprosima::fastdds::dds;
namespace {

// Instances per topic (one per door); resource limits are sized from it and the depth.
constexpr int kMaxInstances = 32;

template <class Qos>
void ApplyCommon(const TopicSpec& spec, Qos& qos) {
  const QosProfile& p = spec.qos;
  const int depth = std::max(p.depth, 1);
  qos.reliability().kind = p.reliability == Reliability::kReliable
                               ? dds::RELIABLE_RELIABILITY_QOS
                               : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = p.durability == Durability::kTransientLocal
                              ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.resource_limits().max_instances = kMaxInstances;
  qos.resource_limits().max_samples_per_instance = depth;
  qos.resource_limits().max_samples = depth * kMaxInstances;
  qos.resource_limits().allocated_samples =
      std::min(qos.resource_limits().allocated_samples, depth * kMaxInstances);
  qos.deadline().period = ToDuration(p.deadline);
  // Manual by topic, asserted by every write: see fastdds_transport.h for why not automatic.
  // The announcement period only serves the other two kinds and stays at its default.
  qos.liveliness().kind = dds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = ToDuration(p.liveliness_lease);
  // Our types are never plain (the header holds a string), so data sharing would be off anyway;
  // say so, so that delivery always goes through the transports.
  qos.data_sharing().off();
  const std::string user = EncodeEndpointUserData({spec.owner, depth});
  qos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(user.begin(), user.end()));
}

}  // namespace

eprosima::fastrtps::Duration_t ToDuration(Duration d) {
  using Limits = std::numeric_limits<std::int32_t>;
  const auto ns = d.count();
  if (ns <= 0 || ns / 1'000'000'000 >= Limits::max()) return eprosima::fastrtps::c_TimeInfinite;
  return {static_cast<std::int32_t>(ns / 1'000'000'000),
          static_cast<std::uint32_t>(ns % 1'000'000'000)};
}

dds::DataWriterQos ToWriterQos(const TopicSpec& spec, dds::DataWriterQos base) {
  ApplyCommon(spec, base);
  return base;
}

dds::DataReaderQos ToReaderQos(const TopicSpec& spec, dds::DataReaderQos base) {
  ApplyCommon(spec, base);
  return base;
}

const char* PolicyName(dds::QosPolicyId_t id) {
  switch (id) {
    case dds::DURABILITY_QOS_POLICY_ID:
      return "durability";
    case dds::PRESENTATION_QOS_POLICY_ID:
      return "presentation";
    case dds::DEADLINE_QOS_POLICY_ID:
      return "deadline";
    case dds::LATENCYBUDGET_QOS_POLICY_ID:
      return "latency_budget";
    case dds::OWNERSHIP_QOS_POLICY_ID:
      return "ownership";
    case dds::LIVELINESS_QOS_POLICY_ID:
      return "liveliness";
    case dds::PARTITION_QOS_POLICY_ID:
      return "partition";
    case dds::RELIABILITY_QOS_POLICY_ID:
      return "reliability";
    case dds::DESTINATIONORDER_QOS_POLICY_ID:
      return "destination_order";
    case dds::DATAREPRESENTATION_QOS_POLICY_ID:
      return "data_representation";
    case dds::TYPECONSISTENCYENFORCEMENT_QOS_POLICY_ID:
      return "type_consistency";
    case dds::DISABLEPOSITIVEACKS_QOS_POLICY_ID:
      return "disable_positive_acks";
    default:
      return "unknown policy";
  }
}

}  // namespace activedoor::runtime::fastdds
