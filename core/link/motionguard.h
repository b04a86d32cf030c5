#pragma once
// The streamer's safety rules, one frame at a time, whatever sends the frames (a gait, a ramp, the live mode):
//   - a pose with any joint outside its calibrated range is never sent: the whole frame is held (the last pose
//     stays), and the reason reported;
//   - a joint asked to move faster than its servo's max speed is slowed to that speed (the step clamped to
//     max_speed x dt), and reported;
//   - the speed rule holds in wire units, after rounding: a channel's number moves at most
//     floor(max_speed x dt x units per radian) units (at least one, the resolution) from the number last sent.
// No allocation per frame (the reason is only written when a frame is held or slowed).

#include "link/servotable.h"

#include <Eigen/Core>
#include <QString>

#include <cmath>

namespace gs {

class MotionGuard {
public:
    enum class Verdict { Sent, Slowed, Held };

    explicit MotionGuard(const ServoTable& table);

    /// The pose the robot is at (the last one sent, or the one read). Must be in range.
    void reset(const Eigen::Ref<const Eigen::VectorXd>& pose);
    const Eigen::VectorXd& last() const { return m_last; }

    /// `target`: the pose asked for (radians); `dt`: seconds since the last pose sent (its scheduled time). On
    /// return last() is what to send: the target, the target slowed, or the previous pose (held).
    Verdict step(const Eigen::Ref<const Eigen::VectorXd>& target, double dt, QString* reason = nullptr);

private:
    bool limitOnWire(double dt, int& worst, double& worstRatio);

    const ServoTable& m_table;
    Eigen::VectorXd m_last, m_previous;
};

/// The move time a frame commands, for the speed rule: the time since the last frame sent (`sinceLastS`), and on an
/// SSC-32 at most the frame's T (`periodS` rounded to whole milliseconds), which is how long the servo has.
double commandedMoveS(LinkProtocol protocol, double sinceLastS, double periodS);

/// Poses from `from` to `to` (both excluded / included: the last one is `to`) at `rateHz`, so that no joint moves
/// faster than `speedScale` x the lesser of its max speed and `speedCap` (rad/s: the walk's own rule,
/// LinkTrack::maxJointSpeed), in wire units after rounding too (so the guard never has to slow a ramp): a straight
/// line in joint space, every joint arriving together.
std::vector<Eigen::VectorXd> rampPoses(const ServoTable& table, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                       double rateHz, double speedScale, double speedCap = HUGE_VAL);

}  // namespace gs
