#include "export/micropythonmodule.h"

#include "base/enumnames.h"
#include "export/cheader.h"
#include "export/codetext.h"

namespace gs {

namespace {

constexpr const char* kPlayer = R"(

def _never():
    return False


def _servos():
    servos = []
    for pin in PINS:
        s = PWM(Pin(pin))
        s.freq(50)
        servos.append(s)
    return servos


def _play(servos, rows, due, stop):
    # Each row at `due`, then PERIOD_US later; None on an emergency stop (the last pulses keep going).
    for row in rows:
        while time.ticks_diff(due, time.ticks_us()) > 0:
            if stop():
                return None
        if stop():
            return None
        for s, us in zip(servos, row):
            s.duty_ns(us * 1000)
        due = time.ticks_add(due, PERIOD_US)
    return due


def play(loops=LOOPS, stop=None):
    """The ramp in, FRAMES `loops` times, the ramp out. `stop`: a function; true stops the walk, the last pose held.
    Default: ESTOP_PIN (open = stop) when set. True when the walk played to its end."""
    if stop is None:
        stop = _never
        if ESTOP_PIN is not None:
            pin = Pin(ESTOP_PIN, Pin.IN, Pin.PULL_UP)
            stop = lambda: pin.value() == 1
    if stop():
        return False
    servos = _servos()
    due = _play(servos, RAMP_IN, time.ticks_us(), stop)
    for _ in range(loops):
        if due is None:
            return False
        due = _play(servos, FRAMES, due, stop)
    return due is not None and _play(servos, RAMP_OUT, due, stop) is not None
)";

void appendTuple(QByteArray& out, const char* name, const std::vector<int>& v)
{
    out += QByteArray(name) + " = (";
    for (size_t i = 0; i < v.size(); ++i)
        out += QByteArray::number(v[i]) + ", ";
    out += ")\n";
}

void appendRows(QByteArray& out, const char* name, const ValueRows& r, double rateHz)
{
    out += QByteArray(name) + " = (\n";
    for (int k = 0; k < r.rows(); ++k) {
        out += "    (";
        for (int i = 0; i < r.width; ++i)
            out += QByteArray::number(r.at(k, i)) + ", ";
        out += "),  # " + QByteArray::number(k) + "  t = " + QByteArray::number(k / rateHz, 'f', 3) + " s\n";
    }
    out += ")\n";
}

long long tupleBytes(long long items) { return (8 + 4 * items + 15) / 16 * 16; }

}  // namespace

long long microPythonTableBytes(const ExportPlan& p)
{
    long long bytes = 0;
    for (const ValueRows* r : {&p.rampIn, &p.frames, &p.rampOut})
        bytes += tupleBytes(r->rows()) + r->rows() * tupleBytes(r->width);
    return bytes;
}

QByteArray microPythonText(const ExportPlan& p, ExportBoard board)
{
    QByteArray out = kPythonEncodingLine;
    out += exportProvenance(p, "micropython", "# ", pythonComment);
    out += "# For MicroPython on the " + enumName(board, kExportBoardNames).toUtf8() +
           ": mpremote cp walk.py :walk.py, then `import walk; walk.play()`.\n"
           "# Run it first with the robot held (docs/export.md). Values: pulse widths in microseconds.\n\n"
           "import time\nfrom machine import Pin, PWM\n\n";
    out += "PERIOD_US = " + QByteArray::number(p.periodUs()) + "  # 1 / " + QByteArray::number(p.rateHz) + " Hz\n";
    out += "LOOPS = " + QByteArray::number(p.loops) + '\n';
    out += "# Emergency stop: a GPIO to GND through a normally-closed switch; open (pressed, a wire off) stops the "
           "walk,\n# the last pose held. None: no switch (play(stop=...) takes a function instead).\n"
           "ESTOP_PIN = None\n";
    out += "JOINTS = (";
    for (const QString& j : p.jointNames)
        out += pythonString(j) + ", ";
    out += ")\n";
    appendTuple(out, "PINS", p.servoIds);
    appendTuple(out, "HOME", p.home.values);
    appendTuple(out, "EXIT", p.exitPose.values);
    out += "# From the home pose to the first frame, at the servos' max speed.\n";
    appendRows(out, "RAMP_IN", p.rampIn, p.rateHz);
    out += "# The walk, one frame a line, PERIOD_US apart.\n";
    appendRows(out, "FRAMES", p.frames, p.rateHz);
    out += "# From the last frame to the exit pose.\n";
    appendRows(out, "RAMP_OUT", p.rampOut, p.rateHz);
    out += kPlayer;
    return out;
}

}  // namespace gs
