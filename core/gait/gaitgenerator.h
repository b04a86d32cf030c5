#pragma once
// Gait generation (section 3.3, Fig. 3): the walk plan gives the COM and swing-foot references; IK-PSO solves
// every frame, warm-started from the previous one with a minimal-displacement pull; the chain is re-rooted at
// the new stance foot when the support leg changes, the joint angles carried over exactly.

#include "gait/gaitframe.h"
#include "gait/gaitparameters.h"
#include "ik/ikgoal.h"
#include "kinematics/robotdescription.h"
#include "pso/swarm.h"

#include <functional>
#include <stop_token>

namespace gs {

struct Gait {
    RobotDescription robot;
    GaitParameters parameters;
    std::vector<GaitFrame> frames;
    QualityReport quality;
    bool cancelled = false;  ///< stopped early: frames holds what was solved
};

/// Optional observation and control of a generation. Callbacks run on the generating thread.
struct GaitControl {
    std::stop_token stop;
    std::function<void(int framesDone, int framesTotal)> progress;
    /// Each frame as soon as it is solved (index from 0): time, phase, step, stance, angles, solver status and
    /// counts, and the achieved and reference COM and swing foot. The report's values (ZMP, margins, torque) come
    /// once the walk is done, from evaluateFrames().
    std::function<void(const GaitFrame& frame, int index, int framesTotal)> onFrame;
    /// The swarm of the frame being solved (throttled to snapshotIntervalMs, with each frame's first and last).
    std::function<void(int index, const SwarmSnapshot& snapshot)> onSnapshot;
    double snapshotIntervalMs = 33.0;
    bool warmStart = true;  ///< false: every frame solved cold (for benchmarks; continuity suffers)
};

struct GaitOutcome {
    std::optional<Gait> gait;
    QString error;       ///< bad parameters or robot, one line per problem (no file named)
    FieldErrors errors;  ///< the same as data ("gait.rate", "robot.links[0].length", ...)
};
/// The slight symmetric crouch a walk starts in (rad, robot joint order): its first frame's starting guess and
/// reference, and the IK playground's.
Eigen::VectorXd walkStartPose();
/// How every frame of a walk is posed, points first: the COM and the swing foot (their targets set per frame), the
/// torso at gait.torso_pitch and the swing sole level, each with the walk's weight; the continuity weight pulls
/// toward the reference. The IK playground poses the leg the same way.
IkGoal walkFrameGoal(const GaitParameters& parameters);

GaitOutcome generateGait(const RobotDescription& robot, const GaitParameters& parameters,
                         const GaitControl& control = {});

/// Recomputes every derived frame value (achieved points, references, ZMP, margins, torque) from the frames'
/// times and angles by forward kinematics, and the report from them and the frames' stored solver status and
/// evaluation counts (its time_ms is left at 0). The generator uses it; tests and importers can too.
void evaluateFrames(const RobotDescription& robot, const GaitParameters& parameters, std::vector<GaitFrame>& frames,
                    QualityReport& report);

PlanInputs planInputs(const RobotDescription& robot, const GaitParameters& parameters);

}  // namespace gs
