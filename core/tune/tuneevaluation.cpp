#include "tune/tuneevaluation.h"

#include "kinematics/jointtable.h"
#include "kinematics/modelfactory.h"
#include "sim/servomodel.h"
#include "sim/simulator.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>

namespace gs {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The robot of a world: every mass times `scale`.
RobotDescription scaledRobot(RobotDescription r, double scale)
{
    BipedDescription& b = r.biped;
    b.torso.mass *= scale;
    b.thigh.mass *= scale;
    b.shank.mass *= scale;
    b.foot.mass *= scale;
    for (PointMass& m : b.pointMasses)
        m.mass *= scale;
    return r;
}

SimSettings worldSettings(const RobotDescription& robot, const TuneSettings& s, const TuneWorld& w)
{
    SimSettings sim;
    sim.friction = s.friction * w.friction;
    if (w.stallTorque != 1.0) {
        const std::vector<ServoSpec> specs = servoSpecs(robot, sim.servo);
        for (size_t j = 0; j < specs.size() && j < 6; ++j)
            sim.servo.stallTorqueOverride[j] = specs[j].stallTorque * w.stallTorque;
    }
    return sim;
}

/// The simulator's checks the tuner takes over as constraints "sim.<name>" (no_fall and stall_torque are the tuner's
/// own walked and stall_torque, with a slope and a margin), whether each is met at most (else at least) its
/// limit, and the scale of its excess in the fitness.
struct SimConstraint {
    const char* name;
    bool atMost;
    double scale;
};
constexpr SimConstraint kSimConstraints[] = {
    {"upright", true, 10.0},   // deg
    {"distance", false, 0.1},  // share of the plan
    {"tracking", true, 5.0},   // deg
    {"feet_down", true, 0.1},  // s
};

TuneWorldResult judgeWorld(const SimResult& r, const TuneWorld& w, double walkingTime)
{
    TuneWorldResult out;
    out.world = w;
    const SimReport& rep = r.report;
    out.fell = rep.fell;
    out.completed = rep.fell ? std::clamp(rep.fallTime / std::max(rep.duration, 1e-9), 0.0, 1.0) : 1.0;
    out.distance = rep.distance;
    out.speed = rep.distance / walkingTime;
    for (const SimJointReport& j : rep.joints)
        out.work += j.work;
    const double mass = makeModel(r.robot)->totalMass();
    out.cost = rep.distance > 1e-6 ? out.work / (mass * r.gravity * rep.distance) : kInf;
    for (const SimJointReport& j : rep.joints)
        out.torqueShare = std::max(out.torqueShare, j.overStall() ? std::max(1.0, j.maxTorque / j.servo.stallTorque)
                                                                  : j.maxTorque / j.servo.stallTorque);
    out.slip = rep.maxSlip;
    out.checks = rep.checks;
    out.simMs = rep.wallMs;
    return out;
}

/// The largest planned joint speed as a share of its servo's max speed, and the joint.
std::pair<double, int> plannedSpeedShare(const Gait& g, const std::vector<ServoSpec>& specs)
{
    double worst = 0.0;
    int joint = 0;
    for (size_t i = 1; i < g.frames.size(); ++i) {
        const double dt = g.frames[i].time - g.frames[i - 1].time;
        for (int j = 0; j < 6 && j < int(specs.size()); ++j) {
            const double share =
                std::abs(g.frames[i].angles[j] - g.frames[i - 1].angles[j]) / dt / specs[size_t(j)].maxSpeed;
            if (share > worst)
                worst = share, joint = j;
        }
    }
    return {worst, joint};
}

/// A constraint of the tuner's own; `scale`: how far past `limit` counts as one unit of violation.
TuneConstraint constraint(const char* name, double value, double limit, double scale, const char* unit, bool atMost,
                          QString detail = {})
{
    const bool met = atMost ? value <= limit : value >= limit;
    return {QLatin1String(name), value, limit, QLatin1String(unit), atMost, met, std::move(detail), scale};
}

/// The simulator's check `c` over the worlds: its worst value, met when met in every world, the world that decided.
TuneConstraint simConstraint(const SimConstraint& c, const std::vector<TuneWorldResult>& worlds)
{
    TuneConstraint out{
        QStringLiteral("sim.") + QLatin1String(c.name), 0.0, 0.0, QString(), c.atMost, true, {}, c.scale};
    bool first = true;
    for (size_t k = 0; k < worlds.size(); ++k)
        for (const SimCheck& s : worlds[k].checks) {
            if (s.name != QLatin1String(c.name))
                continue;
            const bool worse = first || (c.atMost ? s.value > out.value : s.value < out.value);
            if (worse || (!s.met && out.met)) {
                out.value = s.value;
                out.limit = s.limit;
                out.unit = s.unit;
                out.detail = QStringLiteral("world %1: %2").arg(k + 1).arg(s.detail);
            }
            out.met = out.met && s.met;
            first = false;
        }
    return out;
}

/// How badly the constraints are broken, each in its own scale, so the swarm has a slope to follow.
double violation(const std::vector<TuneConstraint>& cs)
{
    double v = 0.0;
    for (const TuneConstraint& c : cs)
        if (!c.met)
            v += std::abs(c.value - c.limit) / c.scale;
    return v;
}

double objectiveScore(TuneObjective o, const std::vector<TuneWorldResult>& worlds, double zmpShare)
{
    double worst = maximised(o) ? kInf : -kInf;
    for (const TuneWorldResult& w : worlds) {
        double s = 0.0;
        switch (o) {
        case TuneObjective::Speed: s = w.speed; break;
        case TuneObjective::CostOfTransport: s = w.cost; break;
        case TuneObjective::Margin: s = std::min(zmpShare, 1.0 - w.torqueShare); break;
        }
        worst = maximised(o) ? std::min(worst, s) : std::max(worst, s);
    }
    return worst;
}

}  // namespace

GaitParameters tuneBaseGait(const GaitParameters& gait, const TuneSettings& settings)
{
    GaitParameters g = gait;
    g.steps = settings.steps;
    return g;
}

CandidateEvaluation evaluateCandidate(const RobotDescription& robot, const GaitParameters& gait,
                                      const TuneSettings& settings, std::stop_token stop)
{
    CandidateEvaluation out;
    QElapsedTimer clock;
    clock.start();
    GaitControl gc;
    gc.stop = stop;
    GaitOutcome generated = generateGait(robot, gait, gc);
    out.generationMs = double(clock.nsecsElapsed()) * 1e-6;
    if (!generated.gait) {
        out.error = generated.error;
        out.fitness = kTuneInvalidFitness;
        return out;
    }
    const Gait& g = *generated.gait;
    if (g.cancelled || stop.stop_requested()) {
        out.cancelled = true;
        return out;
    }
    out.generated = true;
    const double walkingTime = gait.steps * gait.period;
    out.plannedSpeed = gait.stepLength / gait.period;
    double worstStall = 0.0, worstSlip = 0.0, worstCompleted = 1.0;
    QString stallWorld, slipWorld, fallWorld;
    const std::vector<TuneWorld> worlds = settings.robustness.expand();
    for (size_t k = 0; k < worlds.size(); ++k) {
        const TuneWorld& w = worlds[k];
        Gait world = g;
        world.robot = scaledRobot(robot, w.mass);
        SimControl sc;
        sc.stop = stop;
        SimOutcome sim = simulateGait(world, worldSettings(world.robot, settings, w), sc);
        if (!sim.result || sim.result->cancelled) {
            out.cancelled = sim.result.has_value();
            out.error = sim.error;
            out.generated = sim.result.has_value();
            out.fitness = sim.result ? kInf : kTuneInvalidFitness;
            return out;
        }
        out.worlds.push_back(judgeWorld(*sim.result, w, walkingTime));
        const TuneWorldResult& r = out.worlds.back();
        out.simulationMs += r.simMs;
        const QString name = QStringLiteral("world %1").arg(k + 1);
        if (r.torqueShare > worstStall)
            worstStall = r.torqueShare, stallWorld = name;
        if (r.slip > worstSlip)
            worstSlip = r.slip, slipWorld = name;
        if (r.completed < worstCompleted)
            worstCompleted = r.completed, fallWorld = name;
        if (r.fell)
            break;  // it fails in its worst world already (the hardest world is simulated first): spare the others
    }
    const auto [speedShare, speedJoint] = plannedSpeedShare(g, servoSpecs(robot, SimSettings().servo));
    const TuneLimits& l = settings.limits;
    out.constraints = {
        // a fall at the start costs 10
        constraint("walked", worstCompleted, 1.0, 0.1, "", false,
                   fallWorld.isEmpty() ? QString() : fallWorld + QStringLiteral(" fell")),
        constraint("stall_torque", worstStall, l.stallShare, 0.2, "", true, stallWorld),
        constraint("servo_speed", speedShare, l.speedShare, 0.1, "", true, QLatin1String(kBipedJointNames[speedJoint])),
        constraint("ik_converged", g.quality.framesNotConverged, 0.0, 10.0, "frames", true),
        constraint("zmp_margin", g.quality.minZmpMargin, l.zmpMargin, 0.005, "m", false),
        constraint("slip", worstSlip, l.slip, 0.002, "m", true, slipWorld),
    };
    for (const SimConstraint& c : kSimConstraints)
        out.constraints.push_back(simConstraint(c, out.worlds));
    const double halfFoot = 0.5 * (robot.biped.foot.heel + robot.biped.foot.toe);
    out.score = objectiveScore(settings.objective, out.worlds, g.quality.minZmpMargin / std::max(halfFoot, 1e-9));
    const double v = violation(out.constraints);
    out.feasible = v == 0.0 && std::isfinite(out.score);
    if (!out.feasible)
        out.fitness = kTuneInfeasibleFitness + v;
    else
        out.fitness = std::min(maximised(settings.objective) ? -out.score : out.score, 0.999 * kTuneInfeasibleFitness);
    return out;
}

}  // namespace gs
