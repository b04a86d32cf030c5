#pragma once
// What an exported walk tells each servo, frame by frame: the numbers the live link would send, taken from the
// link's own code (ServoTable for the calibration and the units, the dry run's MotionGuard for the range and speed
// rules, rampPoses for the ramps). Every generator (c-header, arduino, maestro-script, micropython) prints these
// numbers and nothing else: one source of truth for what a servo is told (docs/export.md).
//
//   ramp in (home -> first frame) | the gait's frames, `loops` times | ramp out (last frame -> exit pose)
// all one period 1 / rate apart, the ramps at the joints' max speed like the streamer's.

#include "export/exportoptions.h"
#include "gait/gaitgenerator.h"
#include "link/servotable.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace gs {

/// Rows of servo values, one row a frame, one column a servo (in the plan's servo order).
struct ValueRows {
    int width = 0;
    std::vector<int> values;  ///< rows() x width, row after row
    int rows() const { return width > 0 ? int(values.size()) / width : 0; }
    int at(int row, int servo) const { return values[size_t(row) * size_t(width) + size_t(servo)]; }
};

struct ExportPlan {
    QString gaitName;      ///< as given in the request (the file name in the CLI)
    QString gaitChecksum;  ///< SHA-256 of the gait as given (the file's bytes in the CLI)
    QString robotName;
    ExportProtocol protocol = ExportProtocol::Pwm;
    double rateHz = 0.0;
    int loops = 1;
    std::vector<int> servoIds;  ///< servo ID (Dynamixel), channel (Maestro, SSC-32, PCA9685) or pin, per column
    QStringList jointNames;     ///< per column
    ValueRows home;             ///< one row: where the ramp in starts (every joint at 0, clamped into its range)
    ValueRows rampIn, frames, rampOut;
    ValueRows exitPose;  ///< one row: where the walk ends (the gait's first frame, as the streamer's default)
    int slowed = 0;      ///< gait frames the speed rule slowed (their slowed values are what the plan holds)

    int servoCount() const { return int(servoIds.size()); }
    long long periodUs() const;  ///< 1e6 / rate, rounded
};

/// The highest pwm servo id (pin or channel) any board takes; each board's own limit is checked by exportWalk.
inline constexpr int kMaxPwmPin = 255;

struct ExportPlanBuild {
    std::optional<ExportPlan> plan;
    QString error;              ///< why nothing can be exported: the servo table's or the dry run's refusal, named
    bool robotProblem = false;  ///< `error` is the robot's calibration's (the servo table's), not the walk's
};

/// The plan for `gait` on `robot` (its calibration) over `protocol`, `loops` times. Refused, exactly as `stream`
/// refuses: a calibration the protocol cannot drive (ServoTable::build), a first frame outside a calibrated range;
/// and where `stream` would hold a frame, the export refuses it, naming the frame, the joint and the value.
ExportPlanBuild buildExportPlan(const Gait& gait, const RobotDescription& robot, ExportProtocol protocol, int loops,
                                const QString& gaitName = QString(), const QString& gaitChecksum = QString());

}  // namespace gs
