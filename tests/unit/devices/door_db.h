// The door's signal database, loaded once per test binary, and edited copies of it.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "activedoor/can/dbc_parser.h"

namespace activedoor::devices::testing {

inline const can::Database& DoorDb() {
  static const can::Database db = [] {
    auto loaded = can::LoadDbc(ACTIVEDOOR_DOOR_DBC);
    if (!loaded) throw std::runtime_error(loaded.message());
    return std::move(*loaded);
  }();
  return db;
}

// The door database with `from` replaced by `to` (once).
inline can::Database EditedDb(const std::string& from, const std::string& to) {
  std::ifstream in(ACTIVEDOOR_DOOR_DBC);
  std::stringstream text;
  text << in.rdbuf();
  std::string dbc = text.str();
  const auto at = dbc.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  dbc.replace(at, from.size(), to);
  auto db = can::ParseDbc(dbc, "edited.dbc");
  EXPECT_TRUE(db) << db.message();
  return std::move(*db);
}

}  // namespace activedoor::devices::testing
