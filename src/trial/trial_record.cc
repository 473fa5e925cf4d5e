#include "trial/trial_record.h"

#include <iterator>

#include "core/error.h"

namespace rg {
namespace {

constexpr const char* kOutcomeNames[] = {"success", "missed",    "knocked_over", "dropped",
                                         "timeout", "sim_fault", "inside_hand"};

}  // namespace

const char* to_string(TrialOutcome outcome) {
  const int i = static_cast<int>(outcome);
  RG_CHECK(i >= 0 && i < static_cast<int>(std::size(kOutcomeNames)), "bad TrialOutcome");
  return kOutcomeNames[i];
}

TrialOutcome outcome_from_string(const std::string& name) {
  std::string expected;
  for (std::size_t i = 0; i < std::size(kOutcomeNames); ++i) {
    if (name == kOutcomeNames[i]) return static_cast<TrialOutcome>(i);
    expected += (i ? "|" : "") + std::string(kOutcomeNames[i]);
  }
  throw ConfigError("unknown trial outcome '" + name + "' (expected " + expected + ")");
}

}  // namespace rg
