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
// Fast DDS intraprocess delivery is switched off for the whole process: with it, a write would
// run the listener of a reader in the same process on the writer's thread, while the writing
// component's mutex is held, and two components in one process could deadlock.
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
  // Fast DDS's shared-memory transport besides UDPv4. Off by default: in Fast DDS 2.9 a process
  // whose SHM peer was SIGKILLed can hang or crash when it deletes its participant
  // (SharedMemTransport::delete_input_channel), and a killed peer is a case we must survive.
  bool shared_memory = false;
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
