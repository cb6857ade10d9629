// libFuzzer harness of the pose parser (--grasp, scenario poses): text in, seven finite numbers
// or a ConfigError out.
#include <string>

#include "config/scenario.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    tov::fuzz::requireFinite(tov::parsePose(text, "--grasp"), "parsePose returned a non-finite pose");
  } catch (const tov::ConfigError&) {
  } catch (const std::exception& e) {
    tov::fuzz::finding(e.what());
  }
  return 0;
}
