#include "bus_load.h"

#include <cstdio>

namespace activedoor::tools {

BusLoad ComputeBusLoad(const can::Database& db, const can::BitRates& rates,
                       const std::set<std::string>& excluded_nodes) {
  BusLoad load;
  load.rates = rates;
  for (const can::Message& m : db.messages()) {
    if (m.independent_signals) continue;  // VECTOR__INDEPENDENT_SIG_MSG: never on the bus
    if (excluded_nodes.count(m.transmitter) != 0) continue;
    // A frame only excluded nodes receive is not sent either (Drive2_Command on a 1-DOF door).
    bool any_receiver = false, all_excluded = true;
    for (const can::Signal& s : m.signals) {
      for (const std::string& r : s.receivers) {
        any_receiver = true;
        all_excluded = all_excluded && excluded_nodes.count(r) != 0;
      }
    }
    if (any_receiver && all_excluded) continue;
    MessageLoad entry;
    entry.message = &m;
    entry.bits = can::WorstCaseFrameBits(m.extended, m.fd, m.bitrate_switch, m.size);
    entry.frame_us = can::WorstCaseFrameNs(entry.bits, rates) / 1000.0;
    if (m.cycle_time_ms) {
      entry.cycle_ms = static_cast<double>(*m.cycle_time_ms);
      entry.load = entry.frame_us / (entry.cycle_ms * 1000.0);
      load.total += entry.load;
    } else {
      load.uncounted.push_back(m.name);
    }
    load.messages.push_back(entry);
  }
  return load;
}

namespace {

std::string Format(const char* format, auto... args) {
  char line[256];
  std::snprintf(line, sizeof line, format, args...);
  return line;
}

std::string FrameKind(const can::Message& m) {
  if (!m.fd) return "CAN";
  return m.bitrate_switch ? "FD+BRS" : "FD";
}

std::string RatesText(const can::BitRates& rates) {
  return Format("%.0f kbit/s nominal, %.0f kbit/s data", rates.nominal / 1e3, rates.data / 1e3);
}

}  // namespace

std::string FormatText(const BusLoad& load) {
  std::string out = "bit rates: " + RatesText(load.rates) + "\n";
  out += Format("%-6s %-24s %5s %-7s %6s %6s %9s %8s %8s\n", "id", "message", "bytes", "format",
                "bits_n", "bits_d", "frame_us", "cycle_ms", "load_%");
  for (const MessageLoad& e : load.messages) {
    const can::Message& m = *e.message;
    out += Format("%-6s %-24s %5u %-7s %6u %6u %9.2f ", can::FormatId(m.id, m.extended).c_str(),
                  m.name.c_str(), static_cast<unsigned>(m.size), FrameKind(m).c_str(),
                  e.bits.nominal_bits, e.bits.data_bits, e.frame_us);
    out += e.cycle_ms > 0 ? Format("%8.0f %8.3f\n", e.cycle_ms, 100 * e.load)
                          : Format("%8s %8s\n", "event", "-");
  }
  out += Format("total worst-case bus load: %.2f %%\n", 100 * load.total);
  for (const std::string& name : load.uncounted) {
    out += "not counted (no GenMsgCycleTime): " + name + "\n";
  }
  return out;
}

std::string FormatMarkdown(const BusLoad& load) {
  std::string out = "Bit rates: " + RatesText(load.rates) + ".\n\n";
  out +=
      "| id | message | sender | bytes | format | bits nominal | bits data | frame µs | "
      "cycle ms | load % |\n";
  out += "|---|---|---|---:|---|---:|---:|---:|---:|---:|\n";
  for (const MessageLoad& e : load.messages) {
    const can::Message& m = *e.message;
    out += Format("| %s | %s | %s | %u | %s | %u | %u | %.2f | ",
                  can::FormatId(m.id, m.extended).c_str(), m.name.c_str(), m.transmitter.c_str(),
                  static_cast<unsigned>(m.size), FrameKind(m).c_str(), e.bits.nominal_bits,
                  e.bits.data_bits, e.frame_us);
    out += e.cycle_ms > 0 ? Format("%.0f | %.3f |\n", e.cycle_ms, 100 * e.load) : "event | - |\n";
  }
  out += Format("| | **total** | | | | | | | | **%.2f** |\n", 100 * load.total);
  return out;
}

}  // namespace activedoor::tools
