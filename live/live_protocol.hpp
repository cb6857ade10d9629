// The wire format of the live bridge (docs/live_protocol.md): fixed-size little-endian UDP
// datagrams between a real 6-DoF master (the client) and `tovsim live` (the server).
//
//   client -> tovsim  MasterPacket    128 bytes: sequence, timestamp, buttons, handle pose, twist
//   client -> tovsim  WorkloadPacket   64 bytes: sequence, trial, the six NASA-TLX ratings
//   tovsim -> client  WrenchPacket     96 bytes: sequence, timestamps, wrench, flags, trial
//
// Frames: the master base frame m (parallel to the world frame); the handle pose T_mh and its
// twist (v, w) are in frame m, as is the wrench (f, tau). Units: m, m/s, rad/s, N, N m, s.
// Encoding and decoding are pure and allocate nothing.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/se3.hpp"
#include "core/workload.hpp"

namespace tov {

inline constexpr std::uint32_t kLiveMagic = 0x4C564F54u;  ///< "TOVL" as little-endian bytes
inline constexpr std::uint16_t kLiveVersion = 1;
inline constexpr std::uint16_t kMasterPacketType = 1;
inline constexpr std::uint16_t kWrenchPacketType = 2;
inline constexpr std::uint16_t kWorkloadPacketType = 3;
inline constexpr std::size_t kMasterPacketSize = 128;
inline constexpr std::size_t kWrenchPacketSize = 96;
inline constexpr std::size_t kWorkloadPacketSize = 64;

/// Buttons of a MasterPacket (bit mask): end the approach and close the gripper; execute the
/// post-grasp path with the closed grasp; abandon the trial and start again; end the session; the
/// clutch (indexing: while held the slave holds still and the wrench is zero, so the handle can be
/// brought back into its workspace).
enum LiveButton : std::uint32_t {
  kButtonClose = 1u,
  kButtonExecute = 2u,
  kButtonReset = 4u,
  kButtonQuit = 8u,
  kButtonClutch = 16u,
};

/// Flags of a WrenchPacket (bit mask).
enum LiveFlag : std::uint32_t {
  kFlagWatchdog = 1u,   ///< no valid packet for more than the watchdog time: the wrench is zero
  kFlagCueActive = 2u,  ///< the cue exists at this tick (cues on and its gradient feasible)
  kFlagClosed = 4u,     ///< the approach has ended (the gripper is closed): the wrench is zero
  kFlagPaused = 8u,     ///< between trials: a press and release of close begins trial `trial`
  kFlagWorkload = 16u,  ///< the session waits for the NASA-TLX ratings of trial `trial` (WorkloadPacket)
  kFlagClutched = 32u,  ///< the clutch is held: the slave holds still, the wrench is zero
};

/// Client -> tovsim: the handle's state, sampled by the device at `timestamp`.
struct MasterPacket {
  std::uint32_t sequence = 0;           ///< increases by one per packet (wraps at 2^32)
  std::uint32_t buttons = 0;            ///< LiveButton bits, held while pressed
  double timestamp = 0.0;               ///< s, the client's clock (monotonic)
  Vec3 position = Vec3::Zero();         ///< m, handle origin in frame m
  Quat orientation = Quat::Identity();  ///< handle orientation R_mh (unit quaternion w x y z)
  Vec6 twist = Vec6::Zero();            ///< (v m/s, w rad/s), frame m
};

/// tovsim -> client: the cue to render, one per haptic tick.
struct WrenchPacket {
  std::uint32_t sequence = 0;       ///< tovsim's own, increases by one per packet
  std::uint32_t echo_sequence = 0;  ///< the sequence of the last valid MasterPacket
  double timestamp = 0.0;           ///< s, tovsim's session clock (the loop's time)
  double echo_timestamp = 0.0;      ///< s, the timestamp of the last valid MasterPacket
  Vec6 wrench = Vec6::Zero();       ///< (f N, tau N m), frame m, after saturation
  std::uint32_t flags = 0;          ///< LiveFlag bits
  std::uint32_t trial = 0;          ///< the schedule's index of the trial running, rated or next
};

/// Client -> tovsim: a participant's NASA-TLX ratings of trial `trial`, each 0..100 (the scale's 21
/// marks are the multiples of 5; any value in range is kept), in the order of kTlxScaleNames.
/// Sent while the WrenchPackets are flagged kFlagWorkload; its sequence follows the MasterPackets'.
struct WorkloadPacket {
  std::uint32_t sequence = 0;
  std::uint32_t trial = 0;
  double ratings[kTlxScales] = {0, 0, 0, 0, 0, 0};
};

/// Why a datagram was refused.
enum class PacketError { kNone, kSize, kMagic, kVersion, kType, kNonFinite, kQuaternion, kRange };
const char* packetErrorName(PacketError e);

/// Writes `p` into `out` (kMasterPacketSize bytes).
void encodeMasterPacket(const MasterPacket& p, unsigned char* out);
/// Reads a MasterPacket from `n` bytes. Refuses a wrong size, magic, version or type, any
/// non-finite number, and a quaternion whose norm is not within 1e-3 of 1 (else it is normalised).
PacketError decodeMasterPacket(const unsigned char* data, std::size_t n, MasterPacket& p);

void encodeWrenchPacket(const WrenchPacket& p, unsigned char* out);
PacketError decodeWrenchPacket(const unsigned char* data, std::size_t n, WrenchPacket& p);

void encodeWorkloadPacket(const WorkloadPacket& p, unsigned char* out);
/// Refuses a wrong size or header, a non-finite rating, and one outside 0..100 (kRange).
PacketError decodeWorkloadPacket(const unsigned char* data, std::size_t n, WorkloadPacket& p);
/// The type field of a datagram of `n` bytes with a valid magic and version (0 if it has none).
std::uint16_t packetType(const unsigned char* data, std::size_t n);

/// Whether sequence `a` comes after `b`, modulo 2^32 (serial-number arithmetic, RFC 1982).
inline bool sequenceAfter(std::uint32_t a, std::uint32_t b) { return static_cast<std::int32_t>(a - b) > 0; }

}  // namespace tov
