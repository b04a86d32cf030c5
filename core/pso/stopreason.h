#pragma once
// Why a swarm (or a solve built on it) stopped. Results and reports include this header alone.

#include <QString>

#include <optional>

namespace gs {

/// Unreachable: an IK goal the model's geometry proves out of reach inside the joint limits (a solve's status only;
/// a swarm never stops for it). Stalled and MaxIterations: merely not found.
enum class StopReason { Converged, MaxIterations, Stalled, TimeBudget, Cancelled, InvalidInput, Unreachable };

/// Stable names used in JSON and by the CLI: converged, max_iterations, stalled, time_budget, cancelled,
/// invalid_input, unreachable.
QString nameOf(StopReason r);
std::optional<StopReason> stopReasonFromString(const QString& s);

}  // namespace gs
