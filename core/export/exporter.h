#pragma once
// Export a walk as code for the robot's controller (docs/export.md): one call, every check, the text or the reason.

#include "export/exportoptions.h"
#include "gait/gaitgenerator.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace gs {

struct ExportResult {
    QByteArray text;    ///< the file's contents; empty when refused
    QString error;      ///< why nothing can be written: the format, protocol and board that do not go together, a
                        ///< servo value the link would refuse (joint, frame, value), a walk too large for the board
    QStringList notes;  ///< what the user should know (the memory used, what --every does to the timing)
    /// `error` is about the robot's calibration (servo family, range, id), not the walk or the options: a caller
    /// names the robot's file, not the gait's
    bool robotProblem = false;
    bool ok() const { return error.isEmpty(); }
};

ExportResult exportWalk(const Gait& gait, const RobotDescription& robot, const ExportRequest& request);

/// The serial line the exported code plays the walk over, at the rate it writes: the Dynamixel sketch's DXL_BAUD (the
/// protocol's default, as `stream`'s); 0 when no line carries the frames (pins, a PCA9685, a Maestro script, a header).
qint32 exportLineBaud(const ExportRequest& request);
/// What `stream` would refuse of this walk before sending a byte, by the stream's own check (streamRefusal): a
/// flagged gait without `force`, a walk the export's line cannot carry. Empty when it may be exported.
QString exportStreamRefusal(const Gait& gait, const RobotDescription& robot, const ExportRequest& request, bool force,
                            const QString& gaitLabel);

/// The code and data reserve of the arduino sketch beyond its tables, bytes of flash (measured with avr-size on
/// the built-in walk's sketches, docs/export.md).
inline constexpr int kSketchCodeReserveBytes = 4096;
/// The largest array avr-gcc places: 32767 bytes (a signed 16-bit size).
inline constexpr int kAvrMaxArrayBytes = 32767;

}  // namespace gs
