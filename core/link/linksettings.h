#pragma once
// How the streamer talks to a robot (LinkSettings, per connection) and how it plays a gait (PlayOptions, per play).

#include "kinematics/robotdescription.h"
#include "link/linkprotocol.h"

#include <Eigen/Core>
#include <QMetaType>
#include <QString>

#include <cmath>
#include <optional>
#include <vector>

namespace gs {

struct LinkSettings {
    QString portName;  ///< free text: "/dev/ttyUSB0", "COM3", "/dev/pts/5" (pseudo-terminals are not listed)
    qint32 baud = 0;   ///< 0: the protocol's default (protocolDefaultBaud)
    LinkProtocol protocol = LinkProtocol::Text;
    RobotDescription robot;
    bool maestroMultipleTargets = true;  ///< false for the Micro Maestro 6 (no Set Multiple Targets)
    int readTimeoutMs = 100;             ///< per read: no complete reply by then is a timeout (asked again)
    int readRetries = 2;                 ///< a bad reply or a timeout is asked again this many times
    int writeTimeoutMs = 500;            ///< bytes not taken by the line this long: the play fails
    int watchdogMs = 0;                  ///< Dynamixel X Bus Watchdog; 0: LinkSafety::watchdog sizes it
    double liveRateHz = 50.0;            ///< live mode: at most this many poses a second
    bool logFrames = false;              ///< log every frame's bytes (hex); off: only events are logged
};

struct PlayOptions {
    double speed = 1.0;  ///< frame rate factor (2: twice as fast); (0, 10]
    int loops = 1;       ///< the gait played this many times, back to back; >= 1
    /// Where the robot is assumed to stand when its pose cannot be read (SSC-32, text). Default: every joint at 0
    /// (the calibration's neutral), clamped into the calibrated ranges.
    std::optional<Eigen::VectorXd> homePose;
    /// Where a stream ends (also when stopped early). Default: the gait's first frame (standing, feet together).
    std::optional<Eigen::VectorXd> exitPose;
    double rampSpeedScale = 1.0;  ///< ramps move at this fraction of each joint's max speed; (0, 1]
};

/// What the streamer plays: poses at a fixed rate (a Gait's frames' angles, or any keyframed motion).
struct LinkTrack {
    double rateHz = 100.0;
    std::vector<Eigen::VectorXd> poses;  ///< radians, the model's joint order
    /// rad/s: the walk's own speed rule (GaitParameters::maxJointSpeed, trackFromGait). The ramps into and out of the
    /// walk move no joint faster than this either, nor than its servo's max speed (x PlayOptions::rampSpeedScale).
    double maxJointSpeed = HUGE_VAL;
};

enum class LinkState {
    Closed,            ///< no port open
    Idle,              ///< port open, nothing streaming
    Reading,           ///< reading the present pose (capture, or before a ramp-in)
    RampingIn,         ///< from the present (or home) pose to the first frame
    Playing,           ///< the gait's frames
    Paused,            ///< the last pose held (and re-sent, so watchdogs stay fed)
    RampingOut,        ///< to the exit pose
    Live,              ///< single poses as they come, rate-limited
    EmergencyStopped,  ///< torque off or last pose held; play or live again to go on
    Failed,            ///< the link failed; the port is closed; connect again
};

QString linkStateName(LinkState s);

}  // namespace gs

Q_DECLARE_METATYPE(gs::LinkState)
Q_DECLARE_METATYPE(Eigen::VectorXd)
