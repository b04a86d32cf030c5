#pragma once
// What a tuning run searches (docs/tuning.md): the gait fields it varies and their bounds, the objective, the
// constraints a walk must meet, the worlds it must walk in, and the optimiser's budget. Bounds and field values are
// in file units (the gait field table's: m, s, degrees), as the CLI and the report show them.

#include "base/fielderror.h"
#include "pso/psosettings.h"

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace gs {

struct RobotDescription;
struct GaitParameters;

/// File names of the objectives, in enum order.
inline constexpr const char* kTuneObjectiveNames[] = {"speed", "cost_of_transport", "margin"};
enum class TuneObjective {
    Speed,            ///< m/s the simulated robot walks (distance / the walking time, settles excluded), maximised
    CostOfTransport,  ///< servo work / (mass g distance), minimised; the step length stays the user's by default
    Margin,           ///< the worst of the plan's ZMP margin and the servos' torque headroom (both shares), maximised
};
QString nameOf(TuneObjective o);
std::optional<TuneObjective> tuneObjectiveFromString(const QString& s);
/// Whether a larger score is better (speed, margin) or a smaller one (cost of transport).
bool maximised(TuneObjective o);

/// One varied gait field: its path in the project file ("gait.step_length") and its bounds in file units.
struct TuneParameter {
    QString path;
    double lo = 0.0, hi = 0.0;
    bool operator==(const TuneParameter&) const = default;
};

/// One simulated world a candidate must walk in: multipliers of the project's friction, the robot's masses and the
/// servos' stall torques.
struct TuneWorld {
    double friction = 1.0, mass = 1.0, stallTorque = 1.0;
    bool operator==(const TuneWorld&) const = default;
};

/// The worlds of a robustness setting (docs/tuning.md): K = 1 is the plain world; otherwise the friction goes from
/// frictionLo to frictionHi and the masses from massHi to massLo across the K worlds, and the first one (lowest
/// friction, heaviest) also has the servos' stall torques times `weakStall`. K = 3 with the defaults: friction x0.6,
/// masses +10%, stall torque -20%; the plain world; friction x1.4, masses -10%.
struct TuneRobustness {
    int worlds = 3;
    double frictionLo = 0.6, frictionHi = 1.4;
    double massLo = 0.9, massHi = 1.1;
    double weakStall = 0.8;
    std::vector<TuneWorld> expand() const;
    bool operator==(const TuneRobustness&) const = default;
};

/// The constraints' limits (each reported with its value: tuneevaluation.h).
struct TuneLimits {
    double stallShare = 0.8;   ///< every servo's largest torque at most this share of its stall torque
    double speedShare = 0.9;   ///< every joint's planned speed at most this share of its servo's max speed
    double zmpMargin = 0.005;  ///< m, the plan's ZMP at least this far inside the support polygon
    double slip = 0.002;       ///< m, the stance foot's slip in any step at most this
    bool operator==(const TuneLimits&) const = default;
};

struct TuneSettings {
    TuneObjective objective = TuneObjective::Speed;
    /// Empty: defaultTuneParameters() for the project.
    std::vector<TuneParameter> parameters;
    int steps = 8;          ///< every candidate walks this many steps, so walks are compared on the same work
    double friction = 0.8;  ///< the project's friction (the plain world's), as `simulate --friction`
    TuneRobustness robustness;
    TuneLimits limits;
    long long evaluations = 2000;  ///< candidate walks judged (each in every world), the starting walk included
    double timeBudget = 0.0;       ///< s of wall time (0: none)
    int threads = 0;               ///< 0: one per core
    std::uint64_t seed = 1;
    /// The swarm's algorithm (pso/psopresets.h). Clerc's constriction with the global best: at a tuner's budget
    /// (hundreds to thousands of walks, 20 to 100 iterations) it beats `general`, whose slow schedule and
    /// finite-difference local search are made for budgets a hundred times larger (BENCHMARKS.md, section 6).
    QString preset = QStringLiteral("constriction");
    int particles = 20;
    bool operator==(const TuneSettings&) const = default;
};

/// The gait fields a tuning run may vary: every Real field of the gait table but the solver's weights and the
/// reporting threshold. Paths as in the project file ("gait.period").
std::vector<QString> tunableGaitFields();
/// "gait.step_length", "step_length", "gait.torso_pitch" (a shorter spelling of gait.torso_pitch_deg) -> the
/// canonical path, or nothing when it is not a tunable gait field.
std::optional<QString> canonicalTunePath(const QString& name);
/// The field's default search range for this robot and walk, file units, inside the field's allowed range
/// (docs/tuning.md: lengths relative to the leg, times to the pendulum's time constant).
TuneParameter defaultTuneRange(const QString& path, const RobotDescription& robot, const GaitParameters& gait);
/// The default varied fields for the objective (cost of transport keeps the user's step length) with their ranges.
std::vector<TuneParameter> defaultTuneParameters(TuneObjective objective, const RobotDescription& robot,
                                                 const GaitParameters& gait);

/// Every problem of the settings (empty when valid): paths "tune.<what>" or the parameter's own path.
FieldErrors validate(const TuneSettings& s);

/// A gait field's file value and setter by path (the gait field table's).
double tuneFieldValue(const GaitParameters& g, const QString& path);
void setTuneFieldValue(GaitParameters& g, const QString& path, double fileValue);

}  // namespace gs
