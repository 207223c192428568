// `activedoor can ...`: the door bus read and written by name, through the DBC.
//   dump [--interface I] [--dbc F] [--count N] [--timeout S]
//       one line per frame: id, message name, named signals with units and, for protected
//       messages, the E2E status (ok / CRC error / wrong counter); unknown ids raw.
//       --count: stop after N frames; --timeout: stop after S seconds (an error if --count
//       frames have not arrived by then).
//   send <Message.Signal=value ...> [--interface I] [--dbc F] [--counter N]
//       encodes one message (unnamed signals 0, the multiplexor from the chosen multiplexed
//       signal), E2E-protects it with alive counter N (default 0) and sends it once.
//   check <FILE.dbc> [--strict]
//       loads a DBC as dump and send do (tolerant: a malformed statement is skipped, an
//       inconsistency kept) and prints every warning as file:line: what: why, then the counts of
//       messages, signals and nodes. --strict: the first warning is an error (exit 1).
// dump and send read any vehicle's DBC the same tolerant way and say how many warnings it has.
// Frames the codec refuses (a value outside the DBC's range, an unnamed raw value, a frame of
// the wrong length) are still shown, every readable signal with the reason.
// Signals may be named in full (Drive1Cmd_Enable) or without their prefix (Enable); values
// may be numbers or VAL_ labels (Mode=Torque). Defaults: vcan0 and the source tree's
// hal/door.dbc.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "activedoor/can/database.h"
#include "activedoor/can/frame.h"

namespace activedoor::tools {

// `args` are the words after `activedoor can`. Returns the exit code: 0 success, 1 runtime
// failure (no interface, timeout), 2 usage error (bad option, message, signal or value; one
// line on `err` naming which and why).
int CanCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// One `can dump` line for `frame`: id, message, named signals with units and labels, E2E
// status. `e2e_last` keeps the alive counter per id between calls.
std::string DumpLine(const can::Database& db, const can::Frame& frame,
                     std::map<std::uint64_t, std::uint8_t>& e2e_last);

}  // namespace activedoor::tools
