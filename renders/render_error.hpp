// The one exception type of the rendering layer.
#pragma once

#include <stdexcept>

namespace tov {

/// An off-screen rendering, image or video failure, with a message that says what to change.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tov
