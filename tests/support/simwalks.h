#pragma once
// Shared by the physics suites (tst_sim, tst_simverdict): the gaits they simulate (a pose held, the built-in walk)
// and a simulation that must run.

#include "gait/gaitgenerator.h"
#include "io/projectfile.h"
#include "sim/simulator.h"

#include <QtGlobal>

#include <cmath>

namespace gs::test {

/// A gait that holds one pose: `seconds` of frames at `rate`, double support, rooted at the left foot at x = 0.
inline Gait holdPose(const RobotDescription& robot, const Eigen::VectorXd& q, double seconds, double rate = 100.0)
{
    Gait g;
    g.robot = robot;
    const int n = int(std::lround(seconds * rate)) + 1;
    for (int i = 0; i < n; ++i) {
        GaitFrame f;
        f.time = i / rate;
        f.phase = GaitPhase::DoubleSupport;
        f.stance = Side::Left;
        f.stanceX = 0.0;
        f.angles = q;
        g.frames.push_back(f);
    }
    return g;
}

/// Both legs at (hip, knee, ankle), radians.
inline Eigen::VectorXd pose(double hip, double knee, double ankle)
{
    Eigen::VectorXd q(6);
    q << hip, knee, ankle, hip, knee, ankle;
    return q;
}

/// The default project's walk, `stepLength` m a step.
inline Gait projectWalk(double stepLength)
{
    Project p = defaultProject();
    p.gait.stepLength = stepLength;
    GaitOutcome o = generateGait(p.robot, p.gait);
    if (!o.gait)
        qFatal("walk: %s", qPrintable(o.error));
    return *o.gait;
}

/// The built-in walk (the default project's), generated once.
inline const Gait& builtInWalk()
{
    static const Gait gait = projectWalk(defaultProject().gait.stepLength);
    return gait;
}

/// `g` simulated with `s`; the suite stops if the simulator refuses it.
inline SimResult simulate(const Gait& g, const SimSettings& s = {})
{
    SimOutcome o = simulateGait(g, s);
    if (!o.result)
        qFatal("simulate: %s", qPrintable(o.error));
    return std::move(*o.result);
}

}  // namespace gs::test
