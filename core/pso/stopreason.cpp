#include "pso/stopreason.h"

#include "base/enumnames.h"

namespace gs {

namespace {
const char* const kStop[] = {"converged", "max_iterations", "stalled",    "time_budget",
                             "cancelled", "invalid_input",  "unreachable"};
}  // namespace

QString nameOf(StopReason r) { return enumName(r, kStop); }
std::optional<StopReason> stopReasonFromString(const QString& s) { return enumFromName<StopReason>(s, kStop); }

}  // namespace gs
