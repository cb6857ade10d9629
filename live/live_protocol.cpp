#include "live/live_protocol.hpp"

#include <cmath>
#include <cstring>

namespace tov {

namespace {

// Little-endian field writers and readers, independent of the host's byte order.
void putU16(unsigned char* o, std::uint16_t v) {
  o[0] = static_cast<unsigned char>(v);
  o[1] = static_cast<unsigned char>(v >> 8);
}
void putU32(unsigned char* o, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) o[i] = static_cast<unsigned char>(v >> (8 * i));
}
void putF64(unsigned char* o, double x) {
  std::uint64_t v;
  std::memcpy(&v, &x, sizeof v);
  for (int i = 0; i < 8; ++i) o[i] = static_cast<unsigned char>(v >> (8 * i));
}
std::uint16_t getU16(const unsigned char* b) { return static_cast<std::uint16_t>(b[0] | (b[1] << 8)); }
std::uint32_t getU32(const unsigned char* b) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(b[i]) << (8 * i);
  return v;
}
double getF64(const unsigned char* b) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
  double x;
  std::memcpy(&x, &v, sizeof x);
  return x;
}

void putHeader(unsigned char* o, std::uint16_t type) {
  putU32(o, kLiveMagic);
  putU16(o + 4, kLiveVersion);
  putU16(o + 6, type);
}

PacketError checkHeader(const unsigned char* b, std::size_t n, std::size_t size, std::uint16_t type) {
  if (n != size) return PacketError::kSize;
  if (getU32(b) != kLiveMagic) return PacketError::kMagic;
  if (getU16(b + 4) != kLiveVersion) return PacketError::kVersion;
  if (getU16(b + 6) != type) return PacketError::kType;
  return PacketError::kNone;
}

}  // namespace

const char* packetErrorName(PacketError e) {
  switch (e) {
    case PacketError::kNone:
      return "ok";
    case PacketError::kSize:
      return "wrong size";
    case PacketError::kMagic:
      return "bad magic";
    case PacketError::kVersion:
      return "unknown version";
    case PacketError::kType:
      return "wrong type";
    case PacketError::kNonFinite:
      return "non-finite value";
    case PacketError::kQuaternion:
      return "quaternion not unit";
    case PacketError::kRange:
      return "rating outside 0..100";
  }
  return "?";
}

// MasterPacket layout (offsets in bytes): 0 magic u32, 4 version u16, 6 type u16, 8 sequence u32,
// 12 buttons u32, 16 timestamp f64, 24 position 3 f64, 48 quaternion w x y z 4 f64, 80 twist 6 f64.
void encodeMasterPacket(const MasterPacket& p, unsigned char* o) {
  putHeader(o, kMasterPacketType);
  putU32(o + 8, p.sequence);
  putU32(o + 12, p.buttons);
  putF64(o + 16, p.timestamp);
  for (int i = 0; i < 3; ++i) putF64(o + 24 + 8 * i, p.position[i]);
  putF64(o + 48, p.orientation.w());
  putF64(o + 56, p.orientation.x());
  putF64(o + 64, p.orientation.y());
  putF64(o + 72, p.orientation.z());
  for (int i = 0; i < 6; ++i) putF64(o + 80 + 8 * i, p.twist[i]);
}

PacketError decodeMasterPacket(const unsigned char* b, std::size_t n, MasterPacket& p) {
  const PacketError header = checkHeader(b, n, kMasterPacketSize, kMasterPacketType);
  if (header != PacketError::kNone) return header;
  double v[14];  // timestamp, position, quaternion, twist
  for (int i = 0; i < 14; ++i) {
    v[i] = getF64(b + 16 + 8 * i);
    if (!std::isfinite(v[i])) return PacketError::kNonFinite;
  }
  Quat q(v[4], v[5], v[6], v[7]);
  if (std::abs(q.norm() - 1.0) > 1e-3) return PacketError::kQuaternion;
  p.sequence = getU32(b + 8);
  p.buttons = getU32(b + 12);
  p.timestamp = v[0];
  p.position = Vec3(v[1], v[2], v[3]);
  p.orientation = q.normalized();
  for (int i = 0; i < 6; ++i) p.twist[i] = v[8 + i];
  return PacketError::kNone;
}

// WrenchPacket layout: 0 magic u32, 4 version u16, 6 type u16, 8 sequence u32, 12 echo_sequence
// u32, 16 timestamp f64, 24 echo_timestamp f64, 32 wrench 6 f64, 80 flags u32, 84 trial u32, 88 8
// bytes zero.
void encodeWrenchPacket(const WrenchPacket& p, unsigned char* o) {
  std::memset(o, 0, kWrenchPacketSize);
  putHeader(o, kWrenchPacketType);
  putU32(o + 8, p.sequence);
  putU32(o + 12, p.echo_sequence);
  putF64(o + 16, p.timestamp);
  putF64(o + 24, p.echo_timestamp);
  for (int i = 0; i < 6; ++i) putF64(o + 32 + 8 * i, p.wrench[i]);
  putU32(o + 80, p.flags);
  putU32(o + 84, p.trial);
}

PacketError decodeWrenchPacket(const unsigned char* b, std::size_t n, WrenchPacket& p) {
  const PacketError header = checkHeader(b, n, kWrenchPacketSize, kWrenchPacketType);
  if (header != PacketError::kNone) return header;
  p.sequence = getU32(b + 8);
  p.echo_sequence = getU32(b + 12);
  p.timestamp = getF64(b + 16);
  p.echo_timestamp = getF64(b + 24);
  for (int i = 0; i < 6; ++i) p.wrench[i] = getF64(b + 32 + 8 * i);
  p.flags = getU32(b + 80);
  p.trial = getU32(b + 84);
  return PacketError::kNone;
}

// WorkloadPacket layout: 0 magic u32, 4 version u16, 6 type u16, 8 sequence u32, 12 trial u32,
// 16 ratings 6 f64.
void encodeWorkloadPacket(const WorkloadPacket& p, unsigned char* o) {
  putHeader(o, kWorkloadPacketType);
  putU32(o + 8, p.sequence);
  putU32(o + 12, p.trial);
  for (int i = 0; i < kTlxScales; ++i) putF64(o + 16 + 8 * i, p.ratings[i]);
}

PacketError decodeWorkloadPacket(const unsigned char* b, std::size_t n, WorkloadPacket& p) {
  const PacketError header = checkHeader(b, n, kWorkloadPacketSize, kWorkloadPacketType);
  if (header != PacketError::kNone) return header;
  double r[kTlxScales];
  for (int i = 0; i < kTlxScales; ++i) {
    r[i] = getF64(b + 16 + 8 * i);
    if (!std::isfinite(r[i])) return PacketError::kNonFinite;
    if (r[i] < 0.0 || r[i] > 100.0) return PacketError::kRange;
  }
  p.sequence = getU32(b + 8);
  p.trial = getU32(b + 12);
  for (int i = 0; i < kTlxScales; ++i) p.ratings[i] = r[i];
  return PacketError::kNone;
}

std::uint16_t packetType(const unsigned char* b, std::size_t n) {
  if (n < 8 || getU32(b) != kLiveMagic || getU16(b + 4) != kLiveVersion) return 0;
  return getU16(b + 6);
}

}  // namespace tov
