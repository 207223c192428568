// Resolving a message and its signals by name, once, with errors naming what is missing.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "activedoor/can/database.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::devices::detail {

// The message `name` of `db`, or an error naming the database file and the message.
can::Expected<const can::Message*> FindMessage(const can::Database& db, const std::string& name);
// The index of signal `name` in `message`, or an error naming the message and the signal.
can::Expected<std::size_t> FindSignal(const can::Message& message, const std::string& name);

// The message `name` of `db`, which must carry an E2EDataId.
can::Expected<const can::Message*> FindProtectedMessage(const can::Database& db,
                                                        const std::string& name);
// Resolves every (signal name, index out) pair; the first missing one is the error.
can::Status ResolveSignals(const can::Message& message,
                           std::initializer_list<std::pair<const char*, std::size_t*>> signals);
// Checks that the value table of signal `index` maps raw value i to labels[i], for every i,
// and has no other values. The error names the file:line, the value and both labels.
can::Status CheckValueTable(const can::Message& message, std::size_t index,
                            std::span<const char* const> labels);
// Encodes `values` and E2E-protects the frame (advancing the alive counter).
can::Expected<can::Frame> EncodeProtected(const can::Message& message,
                                          const std::vector<double>& values,
                                          can::E2eProtector& protector);

}  // namespace activedoor::devices::detail
