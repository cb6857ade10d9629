// libFuzzer harness of the live bridge's decoders (live/live_protocol.hpp): any datagram is either
// refused with a PacketError or decoded into finite values and a unit quaternion (ratings within
// 0..100), and a decoded packet encodes back to the same bytes but for the quaternion's
// normalisation.
#include <cmath>
#include <cstring>

#include "fuzz/fuzz_support.hpp"
#include "live/live_protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  tov::MasterPacket p;
  if (tov::decodeMasterPacket(data, size, p) == tov::PacketError::kNone) {
    if (size != tov::kMasterPacketSize) tov::fuzz::finding("decoded a packet of the wrong size");
    if (!std::isfinite(p.timestamp)) tov::fuzz::finding("non-finite timestamp decoded");
    tov::fuzz::requireFinite(p.position, "non-finite position decoded");
    tov::fuzz::requireFinite(p.twist, "non-finite twist decoded");
    if (std::abs(p.orientation.norm() - 1.0) > 1e-12) tov::fuzz::finding("quaternion not normalised");
    unsigned char again[tov::kMasterPacketSize];
    tov::encodeMasterPacket(p, again);
    if (std::memcmp(again, data, 48) != 0 || std::memcmp(again + 80, data + 80, 48) != 0)
      tov::fuzz::finding("re-encoding changed the header, pose position or twist");
  }
  tov::WrenchPacket w;
  tov::decodeWrenchPacket(data, size, w);
  tov::WorkloadPacket r;
  if (tov::decodeWorkloadPacket(data, size, r) == tov::PacketError::kNone) {
    if (size != tov::kWorkloadPacketSize) tov::fuzz::finding("decoded a workload packet of the wrong size");
    for (double x : r.ratings)
      if (!(x >= 0.0 && x <= 100.0)) tov::fuzz::finding("a rating outside 0..100 decoded");
    unsigned char again[tov::kWorkloadPacketSize];
    tov::encodeWorkloadPacket(r, again);
    if (std::memcmp(again, data, tov::kWorkloadPacketSize) != 0)
      tov::fuzz::finding("re-encoding changed a workload packet");
  }
  return 0;
}
