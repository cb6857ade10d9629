// The buttons of a haptic trial: what a person at the master asks of it (HapticTrial::press).
// live/ maps its devices' button bits (live/live_protocol.hpp) onto these.
#pragma once

#include "core/enum_names.hpp"

namespace tov {

enum class TrialButton { kClose, kExecute, kReset, kQuit };
inline constexpr Named<TrialButton> kTrialButtonNames[] = {{TrialButton::kClose, "close"},
                                                           {TrialButton::kExecute, "execute"},
                                                           {TrialButton::kReset, "reset"},
                                                           {TrialButton::kQuit, "quit"}};

}  // namespace tov
