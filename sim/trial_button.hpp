// The buttons of a haptic trial: what a person at the master asks of it (HapticTrial::press).
// live/ maps its devices' button bits (live/live_protocol.hpp) onto these.
#pragma once

namespace tov {

enum class TrialButton { kClose, kExecute, kReset, kQuit };

}  // namespace tov
