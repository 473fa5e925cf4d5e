#pragma once
// Result of a call inside the control loop. Loop calls never throw (docs/design.md, "Errors").

namespace rg {

enum class Status {
  kOk,     // carry on
  kError,  // a fault: the caller stops the loop and deactivates
  kStop,   // an orderly end (e.g. a stop request)
};

}  // namespace rg
