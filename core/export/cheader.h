#pragma once
// The c-header format: the plan's servo values as `const` arrays in the protocol's wire units, with the frame
// period, the servo IDs or channels, the joint names and the gait's name and checksum in comments; PROGMEM when
// compiled for AVR (docs/export.md). No code: for a player of one's own (the Arduino sketch includes the same text).

#include "export/codetext.h"
#include "export/exportplan.h"

#include <QByteArray>

namespace gs {

/// The header's text. `standalone`: with `#pragma once` and the comment block (false: the data only, for a sketch).
QByteArray cHeaderText(const ExportPlan& plan, bool standalone = true);
/// The comment that says where the numbers come from, shared by every format: each line starts with `prefix`
/// ("// ", "# ") and ends with a line feed; every name in it (the gait's, the robot's, the joints') passes through
/// `escape` (export/codetext.h), the rest is fixed ASCII.
QByteArray exportProvenance(const ExportPlan& plan, const char* format, const char* prefix,
                            QByteArray (*escape)(const QString&));
/// Bytes the ramps and frames take as 16-bit values (what the sketch stores in flash).
long long cHeaderDataBytes(const ExportPlan& plan);

}  // namespace gs
