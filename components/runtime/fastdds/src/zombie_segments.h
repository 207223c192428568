// Removes the shared-memory segments of Fast DDS participants whose process died without
// deleting them (SIGKILL, a crash): what `fastdds shm clean` does, run once per process before
// its first participant with shared memory. A killed ECU leaves a segment (half a megabyte by
// default) in /dev/shm each time, and a door restarts its ECUs for as long as it lives.
#pragma once

#include <chrono>
#include <string>

namespace activedoor::runtime::fastdds {

// A segment `fastrtps_<16 hex digits>` is dead when nobody holds the flock of its lock file
// `<segment>_el`; its owner holds that lock for as long as it lives, and the kernel drops it
// when the owner dies. Lock files younger than `min_age` are left alone: their owner may be
// between creating and locking them. Port segments (`fastrtps_port<n>`) are shared by every
// participant of a port and are left to Fast DDS, which checks and rebuilds them on open.
// Returns how many segments were removed.
int RemoveZombieSegments(const std::string& directory = "/dev/shm",
                         std::chrono::seconds min_age = std::chrono::seconds(10));

}  // namespace activedoor::runtime::fastdds
