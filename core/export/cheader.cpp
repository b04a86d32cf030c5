#include "export/cheader.h"

#include "base/enumnames.h"

namespace gs {

namespace {

QString unitSentence(ExportProtocol p)
{
    switch (p) {
    case ExportProtocol::Ssc32:
    case ExportProtocol::Pwm: return QStringLiteral("PWM pulse widths, microseconds");
    case ExportProtocol::Maestro: return QStringLiteral("Maestro targets, quarter-microseconds");
    case ExportProtocol::Dxl1: return QStringLiteral("Dynamixel AX counts (0-1023 over 0-300 deg)");
    case ExportProtocol::Dxl2: return QStringLiteral("Dynamixel X counts (0-4095 over 0-360 deg)");
    }
    return QString();
}

/// `name[rows][GS_SERVOS] = { {v, ...}, // k ... };` An empty segment keeps one row (`fallback`): C has no empty
/// arrays; its count macro says 0.
void appendRows(QByteArray& out, const char* name, const ValueRows& rows, const ValueRows& fallback, double rateHz)
{
    const ValueRows& r = rows.rows() > 0 ? rows : fallback;
    out += "static const uint16_t " + QByteArray(name) + "[" + QByteArray::number(r.rows()) +
           "][GS_SERVOS] GS_PROGMEM = {\n";
    for (int k = 0; k < r.rows(); ++k) {
        out += "    {";
        for (int i = 0; i < r.width; ++i)
            out += (i ? ", " : "") + QByteArray::number(r.at(k, i));
        out += "},";
        if (rows.rows() == 0)
            out += "  // placeholder (no frames)";
        else
            out += "  // " + QByteArray::number(k) + "  t = " + QByteArray::number(k / rateHz, 'f', 3) + " s";
        out += '\n';
    }
    out += "};\n";
}

void appendRow(QByteArray& out, const char* type, const char* name, const std::vector<int>& values)
{
    out += "static const " + QByteArray(type) + " " + name + "[GS_SERVOS] = {";
    for (size_t i = 0; i < values.size(); ++i)
        out += (i ? ", " : "") + QByteArray::number(values[i]);
    out += "};\n";
}

}  // namespace

QByteArray exportProvenance(const ExportPlan& p, const char* format, const char* prefix,
                            QByteArray (*escape)(const QString&))
{
    QByteArray out;
    const auto line = [&](const QString& text) { out += prefix + text.toUtf8() + '\n'; };
    out += prefix + (p.gaitName.isEmpty() ? QByteArray("A walk") : escape(p.gaitName)) + " for the robot \"" +
           escape(p.robotName) + "\": written by GaitSwarm (gaitswarm-cli export --format " + format + ")\n";
    if (!p.gaitChecksum.isEmpty())
        line(QStringLiteral("gait SHA-256: %1").arg(p.gaitChecksum));
    line(QStringLiteral("protocol %1: %2; the values are `gaitswarm-cli stream --dry-run --protocol %3`'s")
             .arg(enumName(p.protocol, kExportProtocolNames), unitSentence(p.protocol),
                  protocolName(linkProtocolOf(p.protocol))));
    line(QStringLiteral("%1 frames at %2 Hz (period %3 us), %4 loop(s); ramp in %5 frames, ramp out %6 frames")
             .arg(p.frames.rows())
             .arg(p.rateHz)
             .arg(p.periodUs())
             .arg(p.loops)
             .arg(p.rampIn.rows())
             .arg(p.rampOut.rows()));
    if (p.slowed > 0)
        line(QStringLiteral("%1 frames slowed to the servos' max speed, as the link slows them").arg(p.slowed));
    for (int i = 0; i < p.servoCount(); ++i)
        out += prefix + QByteArray("servo ") + QByteArray::number(i) + ": " + escape(p.jointNames[i]) +
               ", id/channel " + QByteArray::number(p.servoIds[size_t(i)]) + '\n';
    return out;
}

long long cHeaderDataBytes(const ExportPlan& p)
{
    return 2LL * (p.rampIn.values.size() + p.frames.values.size() + p.rampOut.values.size());
}

QByteArray cHeaderText(const ExportPlan& p, bool standalone)
{
    QByteArray out;
    if (standalone) {
        out += exportProvenance(p, "c-header", "// ", cLineComment);
        out += "#pragma once\n\n";
    }
    out += "#include <stdint.h>\n"
           "#if defined(__AVR__)\n"
           "#include <avr/pgmspace.h>\n"
           "#define GS_PROGMEM PROGMEM\n"
           "#define GS_READ(p) pgm_read_word(p)\n"
           "#else\n"
           "#define GS_PROGMEM\n"
           "#define GS_READ(p) (*(p))\n"
           "#endif\n\n";
    out += "#define GS_SERVOS " + QByteArray::number(p.servoCount()) + '\n';
    out += "#define GS_PERIOD_US " + QByteArray::number(p.periodUs()) + "UL  // 1 / " + QByteArray::number(p.rateHz) +
           " Hz\n";
    out += "#define GS_RAMP_IN_FRAMES " + QByteArray::number(p.rampIn.rows()) + '\n';
    out += "#define GS_FRAMES " + QByteArray::number(p.frames.rows()) + '\n';
    out += "#define GS_RAMP_OUT_FRAMES " + QByteArray::number(p.rampOut.rows()) + "\n\n";
    out += "// Per servo: ";
    for (int i = 0; i < p.servoCount(); ++i)
        out += (i ? ", " : "") + cLineComment(p.jointNames[i]);
    out += '\n';
    appendRow(out, "uint8_t", "gs_servo_ids", p.servoIds);
    appendRow(out, "uint16_t", "gs_home", p.home.values);
    appendRow(out, "uint16_t", "gs_exit", p.exitPose.values);
    out += "\n// From the home pose to the first frame, at the joints' max speed.\n";
    appendRows(out, "gs_ramp_in", p.rampIn, p.exitPose, p.rateHz);
    out += "\n// The walk, one frame a line, GS_PERIOD_US apart.\n";
    appendRows(out, "gs_frames", p.frames, p.home, p.rateHz);
    out += "\n// From the last frame to the exit pose.\n";
    appendRows(out, "gs_ramp_out", p.rampOut, p.exitPose, p.rateHz);
    return out;
}

}  // namespace gs
