#include "live/live_device.hpp"

#include <cstdio>

namespace tov {

std::string UdpDevice::describe() const {
  const BridgeStats& s = bridge_.stats();
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "udp:%d: %ld packets received, %ld accepted, %ld dropped (size %ld, header %ld, invalid %ld, "
                "order %ld), %ld sent; watchdog %.0f ms: %ld trips, %ld ticks held",
                bridge_.port(), s.received, s.accepted, s.dropped(), s.dropped_size, s.dropped_header,
                s.dropped_invalid, s.dropped_order, s.sent, bridge_.watchdog() * 1e3, s.watchdog_trips,
                s.watchdog_ticks);
  std::string line = buf;
  if (s.workload > 0) line += "; " + std::to_string(s.workload) + " workload packets";
  if (bridge_.lockstep()) line += "; lockstep";
  if (s.first_trip_time_s >= 0.0) {
    std::snprintf(buf, sizeof buf, "; first trip at t = %.3f s, %.1f ms after the last valid packet",
                  s.first_trip_time_s, s.first_trip_gap_s * 1e3);
    line += buf;
  }
  if (s.watchdog_trips > 1) {
    std::snprintf(buf, sizeof buf, "; last trip at t = %.3f s, %.1f ms after the last valid packet", s.last_trip_time_s,
                  s.last_trip_gap_s * 1e3);
    line += buf;
  }
  return line;
}

}  // namespace tov
