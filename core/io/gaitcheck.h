#pragma once
// A gait read from a file, cross-checked against itself: what can be recomputed from its robot, parameters,
// times and angles is recomputed (the walk plan, forward kinematics, evaluateFrames()'s report) and compared with
// what the file claims. A hand-edited file that claims convergence outside the tolerance, shuffles or reverses its
// times, or carries a report its frames contradict is refused, with the frame, the field, the stored value and
// the recomputed one.

#include "gait/gaitgenerator.h"

#include <QString>

namespace gs {

/// The most frames a gait may have (generated or read): 200000, 1000 s at 200 Hz (the simulator's limit too). A gait
/// JSON file holds about 1.4 kB a frame, so the largest gait file (275 MB) stays under the 512 MiB a reader takes
/// (kMaxFileBytes).
inline constexpr int kMaxGaitFrames = 200000;

/// Frames a complete walk of these parameters has: its duration times the rate, plus the first frame.
long long gaitFrameCount(const RobotDescription& robot, const GaitParameters& parameters);

/// Empty when the gait agrees with itself; otherwise one line "file: path = value: reason" per problem found
/// (at most a handful: the first contradictions tell the story). The robot and parameters must be valid.
QString checkGait(const Gait& gait, const QString& fileLabel);

}  // namespace gs
