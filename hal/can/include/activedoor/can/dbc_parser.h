// A DBC parser for the files vehicles and tools produce, and a validator on top of it.
//
// Understood: VERSION, NS_, BS_, BU_ (also over several lines), BO_, SG_ (with multiplexor
// "M" and "mN"), CM_, BA_DEF_, BA_DEF_DEF_, BA_, VAL_, SIG_VALTYPE_ and // comments. Other legal
// sections (VAL_TABLE_, BO_TX_BU_, EV_, SIG_GROUP_, BA_DEF_REL_, SG_MUL_VAL_, ...) are read
// over. Every message names file:line, what and why, e.g.
//   car.dbc:42: SG_ Brake.Pressure: expected '@1+', '@1-', '@0+' or '@0-' (byte order, sign)
//   after signal length, got '@2+'; statement skipped
//   car.dbc:7: message EngineData: transmitter 'ECM' is not listed in BU_
// After parsing, the database is checked: nodes known, references resolved, signals inside
// their message and not overlapping, ranges representable in the signal's bits, multiplexing
// consistent, FD sizes valid.
//
// Tolerant (the default): a malformed statement is skipped and an inconsistency is kept as
// far as it makes sense (a signal that does not fit its frame stays, and the codec refuses
// it); both become Database::warnings() and loading goes on. Only an unterminated string and
// an unreadable file are errors.
// Strict: every warning is an error and the first one stops the load. The project's own
// databases (hal/door.dbc) must load strictly.
#pragma once

#include <string>
#include <string_view>

#include "activedoor/can/database.h"
#include "activedoor/can/status.h"

namespace activedoor::can {

struct DbcOptions {
  bool strict = false;  // every warning is an error
};

// `file_name` is used in messages only ("hal/door.dbc").
Expected<Database> ParseDbc(std::string_view text, std::string_view file_name,
                            const DbcOptions& options = {});

// Reads and parses a file; messages name the path.
Expected<Database> LoadDbc(const std::string& path, const DbcOptions& options = {});

}  // namespace activedoor::can
