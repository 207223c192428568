// Helpers shared by the hal/can tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "activedoor/can/database.h"
#include "activedoor/can/dbc_parser.h"

namespace activedoor::can::testing {

// The door's database (hal/door.dbc), parsed once, strictly (it must stay clean).
inline const Database& DoorDatabase() {
  static const Database database = [] {
    Expected<Database> loaded = LoadDbc(ACTIVEDOOR_DOOR_DBC, {.strict = true});
    if (!loaded) ADD_FAILURE() << loaded.message();
    return loaded ? std::move(loaded.value()) : Database();
  }();
  return database;
}

inline const Message& DoorMessage(const std::string& name) {
  const Message* message = DoorDatabase().FindMessage(name);
  if (message == nullptr) {
    ADD_FAILURE() << "door.dbc has no message " << name;
    static const Message kEmpty;
    return kEmpty;
  }
  return *message;
}

}  // namespace activedoor::can::testing
