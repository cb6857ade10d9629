#include "clients/simulated_device.hpp"

#include <cmath>
#include <stdexcept>

namespace tov::client {

SimulatedDevice::SimulatedDevice(const SimulatedDeviceParams& p) : p_(p) {
  if (!(p.mass > 0.0) || !(p.inertia > 0.0))
    throw std::invalid_argument("simulated device: mass and inertia must be positive");
  if (!(p.workspace_half_extent.minCoeff() > 0.0))
    throw std::invalid_argument("simulated device: workspace half extents must be positive (m)");
  if (p.damping < 0.0 || p.damping_rotation < 0.0 || p.hand_stiffness < 0.0 || p.hand_damping < 0.0 ||
      p.hand_stiffness_rotation < 0.0 || p.hand_damping_rotation < 0.0)
    throw std::invalid_argument("simulated device: stiffness and damping must not be negative");
  const auto channels = [](int n) { return n == 0 || n == 3; };
  if (!channels(p.force_channels) || !channels(p.torque_channels))
    throw std::invalid_argument("simulated device: force and torque channels must be 0 or 3");
  state_.position = p.workspace_centre;
  hand_position_ = p.workspace_centre;
}

DeviceDescription SimulatedDevice::description() const {
  DeviceDescription d;
  d.name = p_.name;
  d.force_channels = p_.force_channels;
  d.torque_channels = p_.torque_channels;
  d.workspace_half_extent = p_.workspace_half_extent;
  return d;
}

void SimulatedDevice::writeWrench(const Vec6& wrench) {
  wrench_.head<3>() = p_.force_channels == 3 ? Vec3(wrench.head<3>()) : Vec3::Zero();
  wrench_.tail<3>() = p_.torque_channels == 3 ? Vec3(wrench.tail<3>()) : Vec3::Zero();
}

void SimulatedDevice::reset(const Vec3& position, const Quat& q, const Vec6& twist) {
  state_.position = position;
  state_.orientation = q.normalized();
  state_.twist = twist;
  wrench_.setZero();
  clampToWorkspace();
}

double SimulatedDevice::kineticEnergy() const {
  return 0.5 * p_.mass * state_.twist.head<3>().squaredNorm() + 0.5 * p_.inertia * state_.twist.tail<3>().squaredNorm();
}

void SimulatedDevice::advance(double dt) {
  if (!(dt > 0.0)) return;
  const double hand = hand_connected_ ? 1.0 : 0.0;
  // Translation: the explicit forces (hand spring, the hand's damping toward its own velocity, the
  // rendered force), then the damping implicitly: (m + dt b_total) v+ = m v + dt f_explicit.
  Vec3 v = state_.twist.head<3>();
  const Vec3 f = hand * (p_.hand_stiffness * (hand_position_ - state_.position) + p_.hand_damping * hand_velocity_) +
                 wrench_.head<3>();
  const double b = p_.damping + hand * p_.hand_damping;
  v = (p_.mass * v + dt * f) / (p_.mass + dt * b);
  state_.twist.head<3>() = v;
  state_.position += dt * v;

  // Rotation: the hand pulls R_mh back to identity along its rotation vector (in m).
  Vec3 w = state_.twist.tail<3>();
  const Eigen::AngleAxisd aa(state_.orientation);
  const Vec3 rotvec = aa.angle() * aa.axis();
  const Vec3 tau = -hand * p_.hand_stiffness_rotation * rotvec + wrench_.tail<3>();
  const double br = p_.damping_rotation + hand * p_.hand_damping_rotation;
  w = (p_.inertia * w + dt * tau) / (p_.inertia + dt * br);
  state_.twist.tail<3>() = w;
  const double angle = w.norm() * dt;
  // w is in frame m: the increment multiplies from the left.
  if (angle > 0.0)
    state_.orientation = (Quat(Eigen::AngleAxisd(angle, w.normalized())) * state_.orientation).normalized();

  clampToWorkspace();
}

void SimulatedDevice::clampToWorkspace() {
  for (int i = 0; i < 3; ++i) {
    const double lo = p_.workspace_centre[i] - p_.workspace_half_extent[i];
    const double hi = p_.workspace_centre[i] + p_.workspace_half_extent[i];
    if (state_.position[i] >= hi) {
      state_.position[i] = hi;
      if (state_.twist[i] > 0.0) state_.twist[i] = 0.0;
    } else if (state_.position[i] <= lo) {
      state_.position[i] = lo;
      if (state_.twist[i] < 0.0) state_.twist[i] = 0.0;
    }
  }
}

}  // namespace tov::client
