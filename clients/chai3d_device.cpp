// A CHAI3D device (cGenericHapticDevice) as a HapticDevice: docs/chai3d_devices.md gives the frames
// and the device files. Compiled only with -DTOV_CHAI3D=ON where CHAI3D is found; untested here (no
// CHAI3D and no device on the machine it was written on).
#include "clients/chai3d_device.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <chai3d.h>

namespace tov::client {

namespace {

Vec3 toEigen(const chai3d::cVector3d& v) { return Vec3(v.x(), v.y(), v.z()); }
chai3d::cVector3d toChai(const Vec3& v) { return chai3d::cVector3d(v.x(), v.y(), v.z()); }

// The user switches, in CHAI3D's order, as the protocol's buttons.
constexpr std::uint32_t kSwitchButtons[] = {kButtonClose, kButtonExecute, kButtonClutch, kButtonReset};

class Chai3dDevice final : public HapticDevice {
 public:
  Chai3dDevice(chai3d::cGenericHapticDevicePtr device, const Mat3& R_mc) : device_(std::move(device)), R_mc_(R_mc) {
    const chai3d::cHapticDeviceInfo info = device_->getSpecifications();
    description_.name = info.m_manufacturerName + " " + info.m_modelName;
    description_.force_channels = info.m_actuatedPosition ? 3 : 0;
    description_.torque_channels = info.m_actuatedRotation ? 3 : 0;
    // CHAI3D gives the largest sphere inside the workspace: the cube inside that sphere.
    description_.workspace_half_extent = Vec3::Constant(info.m_workspaceRadius / std::sqrt(3.0));
    description_.max_force = info.m_maxLinearForce;
    description_.max_torque = info.m_actuatedRotation ? info.m_maxAngularTorque : 0.0;
  }
  ~Chai3dDevice() override {
    device_->setForceAndTorqueAndGripperForce(chai3d::cVector3d(0, 0, 0), chai3d::cVector3d(0, 0, 0), 0.0);
    device_->close();
  }

  DeviceDescription description() const override { return description_; }
  void advance(double) override {}  // a real device's time is the wall clock

  void writeWrench(const Vec6& wrench) override {
    // Frame m to CHAI3D's frame c; a channel the device lacks is not commanded.
    const Vec3 f = description_.force_channels == 3 ? Vec3(R_mc_.transpose() * wrench.head<3>()) : Vec3::Zero();
    const Vec3 tau = description_.torque_channels == 3 ? Vec3(R_mc_.transpose() * wrench.tail<3>()) : Vec3::Zero();
    device_->setForceAndTorqueAndGripperForce(toChai(f), toChai(tau), 0.0);
  }

  void read(HandleState& s) override {
    chai3d::cVector3d p, v, w;
    chai3d::cMatrix3d R;
    device_->getPosition(p);
    device_->getRotation(R);
    device_->getLinearVelocity(v);
    device_->getAngularVelocity(w);
    Mat3 R_ch;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R_ch(i, j) = R(i, j);
    s.position = R_mc_ * toEigen(p);
    s.orientation = Quat(R_mc_ * R_ch).normalized();
    s.twist.head<3>() = R_mc_ * toEigen(v);
    s.twist.tail<3>() = R_mc_ * toEigen(w);
    s.buttons = 0;
    for (int i = 0; i < 4; ++i) {
      bool on = false;
      if (device_->getUserSwitch(i, on) && on) s.buttons |= kSwitchButtons[i];
    }
  }

 private:
  chai3d::cGenericHapticDevicePtr device_;
  Mat3 R_mc_;
  DeviceDescription description_;
};

}  // namespace

std::unique_ptr<HapticDevice> makeChai3dDevice(int index, const Mat3& R_mc) {
  // The handler lists the devices once; it can go after the device is taken (a shared pointer).
  chai3d::cHapticDeviceHandler handler;
  const unsigned int n = handler.getNumDevices();
  if (index < 0 || static_cast<unsigned int>(index) >= n)
    throw std::runtime_error("chai3d: no device " + std::to_string(index) + " (" + std::to_string(n) + " found)");
  chai3d::cGenericHapticDevicePtr device;
  if (!handler.getDevice(device, static_cast<unsigned int>(index)) || !device)
    throw std::runtime_error("chai3d: device " + std::to_string(index) + " is not available");
  if (!device->open()) throw std::runtime_error("chai3d: device " + std::to_string(index) + " does not open");
  if (!device->calibrate()) {
    device->close();
    throw std::runtime_error("chai3d: device " + std::to_string(index) + " does not calibrate");
  }
  return std::make_unique<Chai3dDevice>(std::move(device), R_mc);
}

}  // namespace tov::client
