// libFuzzer harness of the batch-record reader that resume and merge use (jobs/*.json): text in,
// a record or a std::exception out; a record read back must write the same JSON again.
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "study/haptic_results.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tov::TrialRecord record;
  try {
    record = tov::recordFromJson(nlohmann::json::parse(text));
  } catch (const std::exception&) {
    return 0;  // resume redoes the trial; merge reports the file
  }
  tov::fuzz::requireFinite(record.grasp, "a record with a non-finite grasp");
  if (!std::isfinite(record.tov.H) || !std::isfinite(record.mean_joint_speed))
    tov::fuzz::finding("a non-finite record value");
  for (const tov::CostValue& c : record.costs)
    if (!std::isfinite(c.value)) tov::fuzz::finding("a non-finite cost in a record");
  const tov::TrialRecord again = tov::recordFromJson(tov::recordJson(record));
  if (tov::recordJson(again) != tov::recordJson(record)) tov::fuzz::finding("a record does not read back as written");
  return 0;
}
