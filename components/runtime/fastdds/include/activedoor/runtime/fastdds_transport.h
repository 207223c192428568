// The Fast DDS binding of the runtime's Transport: one DomainParticipant with one Publisher and
// one Subscriber per transport (one transport per process or executor), topics created once per
// name and shared by every port on them. QosProfile maps onto DDS QoS as follows:
//   reliability, durability    -> the same policies
//   depth                      -> KEEP_LAST history of that depth (per door instance)
//   deadline (0: none)         -> DEADLINE period, offered by writers, requested by readers
//   liveliness_lease (0: none) -> MANUAL_BY_TOPIC liveliness, lease as given; every write asserts
// Every endpoint carries EndpointUserData (owner, depth) in its USER_DATA, because discovery
// announces neither, so `activedoor topic info` can show them.
//
// Liveliness is asserted by writing, not automatically, for two reasons. Fast DDS 2.9 renews
// AUTOMATIC (and MANUAL_BY_PARTICIPANT) liveliness kind-wide on the reader's side: a liveliness
// message from any live participant renews every remote writer of that kind (eProsima/Fast-DDS
// issue 4373, fixed only in later releases). With two ECUs running, a SIGKILLed one therefore
// never lost liveliness; its writers vanished only when the participant lease dropped it, and
// that removal is not reported as a loss, so liveliness_losses stayed 0. Manual-by-topic
// liveliness is renewed per writer, by the data the reader receives from it. And a writer that
// stops writing is lost, so a hung component (a callback that never returns, a stuck loop) is
// noticed as well as a dead process. The lease belongs to topics written periodically (the
// `control` profile: 100 Hz with a 20 ms deadline). A writer that falls silent on purpose (motion
// control while another law drives) is reported lost after one lease and alive again with its
// next sample; readers that act on a lost writer must tolerate that.
//
// The participant lease (FastDdsOptions::participant_lease, announcements every third of it) is
// the backstop for topics without a liveliness lease: after it, a dead process's participant,
// its reliable writers and their resources are dropped and match counts fall.
//
// Same-host delivery. Between processes of one host samples go through Fast DDS's
// shared-memory transport (FastDdsOptions::shared_memory); within one process Fast DDS's
// intraprocess delivery hands a sample to the readers of the process inside Write, on the
// writer's thread, with no transport at all. Listeners therefore run on Fast DDS threads and on
// writer threads, where the writing component may hold its mutex: the transport says so
// (calls_listeners_on_own_threads), and the executor's LoopDeliveryTransport (loop_delivery.h)
// posts a reader callback to the loop unless the component's lock can be had at once by a thread
// that holds none, so that no component lock is ever waited for on those threads.
//
// Shared memory and a SIGKILLed peer. Fast DDS 2.9 was seen to hang or crash in
// SharedMemTransport::delete_input_channel, deleting a participant whose peer had been
// SIGKILLed. The test FastDdsTransport.SurvivorOfASigkilledSharedMemoryPeer... kills four peers
// at 1 kHz in both directions and deletes the survivor's participant right after the last kill;
// with Fast DDS 2.9.1 it passes, before and after this binding's measures, so the failure was not
// reproduced. What is done so that a killed peer stays a case the survivor rides out:
//   * Loss is noticed through liveliness asserted by writing (above), per writer, whichever
//     transport carried the samples, and the participant lease drops the rest.
//   * Data sharing stays off (fastdds_qos.cc): it needs plain types, and ours hold strings.
//   * A killed process leaves its segment in /dev/shm. The first shared-memory participant of a
//     process removes such dead segments (zombie_segments.h, the rule `fastdds shm clean` uses),
//     so an ECU restarted again and again does not fill /dev/shm. Ports are shared by every
//     participant and are left to Fast DDS, which health-checks a port on open and rebuilds one
//     a dead process left unusable.
//   * FastDdsOptions::shared_memory = false (a deployment's `same_host_transport: udp`) goes
//     back to UDPv4 only, for processes that stand for separate ECUs and for a host where shared
//     memory misbehaves (the SIGKILL test is the check to run there).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "activedoor/runtime/clock.h"
#include "activedoor/runtime/result.h"
#include "activedoor/runtime/transport.h"

namespace activedoor::runtime {

struct FastDdsOptions {
  int domain_id = 42;
  std::string participant_name;  // shown by discovery tools; empty: "activedoor"
  // Fast DDS's shared-memory transport beside UDPv4, for peers on the same host (see above for
  // a SIGKILLed peer). Ignored, UDPv4 only, when source_clock is set: the ordering argument of a
  // simulated clock shared by processes (shared_clock.h) rests on one in-order path per
  // participant, which UDP gives; with shared memory beside it a peer's packets could take two
  // paths (shared memory for data, UDP for what is sent before the peer is known as local).
  bool shared_memory = true;
  // Stamps every write with this clock as the DDS source timestamp (null: Fast DDS stamps with
  // the wall clock). A simulated clock shared by processes orders deliveries by it.
  const Clock* source_clock = nullptr;
  // How long peers keep this participant without hearing from it (Fast DDS's default: 20 s).
  // A few seconds: well beyond the control profile's 500 ms liveliness lease, which notices a
  // dead or hung writer first, and beyond a loaded machine's scheduling delays, yet short
  // enough that a dead ECU's command and state writers are dropped in seconds, not in 20. A
  // lease the XML profile of the process sets (FASTRTPS_DEFAULT_PROFILES_FILE) wins.
  Duration participant_lease = std::chrono::seconds(3);
};

// Creates the participant. Reader callbacks run on Fast DDS threads; a ReaderPort's destructor
// waits for a callback in progress, so do not destroy a reader while holding a lock its
// listener takes. Ports keep the participant alive, so they may outlive the transport.
Expected<std::unique_ptr<Transport>> CreateFastDdsTransport(const FastDdsOptions& options);

// What an endpoint announces in USER_DATA, as text "owner=<owner>;depth=<n>".
struct EndpointUserData {
  std::string owner;  // TopicSpec::owner, "<ecu>/<component>"
  int depth = 0;      // keep-last depth; 0 when unknown
};
std::string EncodeEndpointUserData(const EndpointUserData& data);
// Tolerates foreign USER_DATA: text without "key=value" fields becomes the owner.
EndpointUserData DecodeEndpointUserData(std::string_view text);

}  // namespace activedoor::runtime
