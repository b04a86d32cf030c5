#include "export/arduinosketch.h"

#include "base/enumnames.h"
#include "export/cheader.h"

namespace gs {

namespace {

// The player, the same for every driver: gs_begin(), gs_send(row) and gs_stop() come from the driver's part.
constexpr const char* kPlayer = R"(
// Emergency stop: ESTOP_PIN to GND through a normally-closed switch. Open (pressed, or a wire off) stops the walk:
// torque off on Dynamixels, else the last pose held. Nothing connected: the walk does not start.
const uint8_t ESTOP_PIN = @ESTOP@;
const uint16_t LOOPS = @LOOPS@;  // the walk this many times between the ramps

static unsigned long gs_next;  // micros() at which the next frame is due: a schedule, so no lateness adds up

static bool gs_stopped() { return digitalRead(ESTOP_PIN) == HIGH; }

// Plays `count` rows, each GS_PERIOD_US after the last; false on an emergency stop.
static bool gs_play(const uint16_t (*rows)[GS_SERVOS], uint16_t count)
{
    uint16_t row[GS_SERVOS];
    for (uint16_t k = 0; k < count; ++k) {
        for (uint8_t i = 0; i < GS_SERVOS; ++i)
            row[i] = GS_READ(&rows[k][i]);
        while ((long)(micros() - gs_next) < 0)
            if (gs_stopped())
                return false;
        if (gs_stopped())
            return false;
        gs_send(row);
        gs_next += GS_PERIOD_US;
    }
    return true;
}

void setup()
{
    pinMode(ESTOP_PIN, INPUT_PULLUP);
    if (gs_stopped()) {
        gs_hold();
        return;
    }
    gs_begin();
    gs_next = micros();
    bool ok = gs_play(gs_ramp_in, GS_RAMP_IN_FRAMES);
    for (uint16_t n = 0; ok && n < LOOPS; ++n)
        ok = gs_play(gs_frames, GS_FRAMES);
    if (ok)
        ok = gs_play(gs_ramp_out, GS_RAMP_OUT_FRAMES);
    if (!ok)
        gs_stop();
}

void loop() {}  // the walk plays once per reset or power-up
)";

constexpr const char* kServoDriver = R"(
// PWM servos on the board's pins through the Servo library: servo id = pin; 500-2500 us, never clamped inside.
static Servo gs_servo[GS_SERVOS];

static void gs_hold()
{
    for (;;)
        delay(1000);
}

static void gs_begin()
{
    for (uint8_t i = 0; i < GS_SERVOS; ++i)
        gs_servo[i].attach(gs_servo_ids[i], 500, 2500);
}

static void gs_send(const uint16_t* row)
{
    for (uint8_t i = 0; i < GS_SERVOS; ++i)
        gs_servo[i].writeMicroseconds(row[i]);
}

static void gs_stop() { gs_hold(); }  // the Servo library keeps sending the last pulses
)";

constexpr const char* kPca9685Driver = R"(
// PWM servos on a PCA9685 (NXP datasheet, section 7.3): servo id = its channel. Registers: MODE1 0x00, MODE2 0x01,
// LEDn_ON_L 0x06 + 4n (ON_L, ON_H, OFF_L, OFF_H), PRE_SCALE 0xFE (written only while MODE1's SLEEP bit is set).
const uint8_t PCA9685_ADDRESS = @ADDRESS@;
const uint8_t PCA9685_PRESCALE = @PRESCALE@;  // round(25 MHz / (4096 x 50 Hz)) - 1: a 4096 x 122 / 25 us period

static void gs_register(uint8_t reg, uint8_t value)
{
    Wire.beginTransmission(PCA9685_ADDRESS);
    Wire.write(reg);
    Wire.write(value);
    Wire.endTransmission();
}

static void gs_hold()
{
    for (;;)
        delay(1000);
}

static void gs_begin()
{
    Wire.begin();
    Wire.setClock(400000);
    gs_register(0x00, 0x10);  // MODE1: SLEEP, so that PRE_SCALE takes
    gs_register(0xFE, PCA9685_PRESCALE);
    gs_register(0x01, 0x04);  // MODE2: OUTDRV, totem-pole outputs (the default)
    gs_register(0x00, 0x20);  // MODE1: awake, register auto-increment
    delayMicroseconds(500);   // the oscillator settles within 500 us
}

static void gs_send(const uint16_t* row)
{
    for (uint8_t i = 0; i < GS_SERVOS; ++i) {
        // Pulse microseconds to counts of the 4096-count period: us x 4096 / (4096 x 122 / 25) = us x 25 / 122.
        const uint16_t off = (uint16_t)(((uint32_t)row[i] * 25 + 61) / 122);
        Wire.beginTransmission(PCA9685_ADDRESS);
        Wire.write((uint8_t)(0x06 + 4 * gs_servo_ids[i]));
        Wire.write((uint8_t)0);  // ON at count 0
        Wire.write((uint8_t)0);
        Wire.write((uint8_t)(off & 0xFF));  // OFF at the pulse's end
        Wire.write((uint8_t)(off >> 8));
        Wire.endTransmission();
    }
}

static void gs_stop() { gs_hold(); }  // the PCA9685 keeps its last pulses
)";

constexpr const char* kDxlPort = R"(
// Dynamixel protocol @VERSION@ on @PORT@ at @BAUD@ baud (the servos' factory rate), broadcast Sync Write of Goal
// Position: the packets `gaitswarm-cli stream --protocol dxl@VERSION_SHORT@` sends. The sketch only writes: wire the bus
// through a half-duplex adapter; DXL_DIR_PIN (-1: none) is held HIGH (transmit).
#define GS_DXL @PORT@
const unsigned long DXL_BAUD = @BAUD@;
const int8_t DXL_DIR_PIN = -1;
)";

constexpr const char* kDxlCommon = R"(
static void gs_begin()
{
    if (DXL_DIR_PIN >= 0) {
        pinMode(DXL_DIR_PIN, OUTPUT);
        digitalWrite(DXL_DIR_PIN, HIGH);
    }
    GS_DXL.begin(DXL_BAUD);
    gs_torque(1);
}

static void gs_hold()
{
    for (;;)
        delay(1000);
}

static void gs_stop()
{
    gs_torque(0);
    GS_DXL.flush();
    gs_hold();
}
)";

constexpr const char* kDxl1 = R"(
static uint8_t gs_sum;  // FF FF ID LEN INST PARAM... ~(ID + LEN + INST + PARAM...)

static void gs_put(uint8_t b)
{
    GS_DXL.write(b);
    gs_sum += b;
}

static void gs_packet(uint8_t id, uint8_t instruction, uint8_t parameters)
{
    GS_DXL.write((uint8_t)0xFF);
    GS_DXL.write((uint8_t)0xFF);
    gs_sum = 0;
    gs_put(id);
    gs_put(parameters + 2);
    gs_put(instruction);
}

static void gs_end() { GS_DXL.write((uint8_t)~gs_sum); }

static void gs_torque(uint8_t on)  // Write (0x03) of Torque Enable (24)
{
    gs_packet(0xFE, 0x03, 2);
    gs_put(24);
    gs_put(on);
    gs_end();
}

static void gs_send(const uint16_t* row)  // Sync Write (0x83) of Goal Position (30, 2 bytes)
{
    gs_packet(0xFE, 0x83, 2 + 3 * GS_SERVOS);
    gs_put(30);
    gs_put(2);
    for (uint8_t i = 0; i < GS_SERVOS; ++i) {
        gs_put(gs_servo_ids[i]);
        gs_put((uint8_t)(row[i] & 0xFF));
        gs_put((uint8_t)(row[i] >> 8));
    }
    gs_end();
}
)";

constexpr const char* kDxl2 = R"(
// FF FF FD 00 ID LEN_L LEN_H INST PARAM... CRC_L CRC_H, CRC-16 (polynomial 0x8005, initial 0) over FF..PARAM. No
// byte stuffing is ever needed: an ID is at most 252 and a goal's second byte at most 0x0F, so FF FF never occurs.
static uint16_t gs_crc;

static void gs_put(uint8_t b)
{
    GS_DXL.write(b);
    gs_crc ^= (uint16_t)b << 8;
    for (uint8_t bit = 0; bit < 8; ++bit)
        gs_crc = (gs_crc & 0x8000) ? (uint16_t)((gs_crc << 1) ^ 0x8005) : (uint16_t)(gs_crc << 1);
}

static void gs_packet(uint8_t id, uint8_t instruction, uint16_t parameters)
{
    gs_crc = 0;
    gs_put(0xFF);
    gs_put(0xFF);
    gs_put(0xFD);
    gs_put(0x00);
    gs_put(id);
    gs_put((uint8_t)((parameters + 3) & 0xFF));
    gs_put((uint8_t)((parameters + 3) >> 8));
    gs_put(instruction);
}

static void gs_end()
{
    const uint16_t crc = gs_crc;
    GS_DXL.write((uint8_t)(crc & 0xFF));
    GS_DXL.write((uint8_t)(crc >> 8));
}

static void gs_torque(uint8_t on)  // Write (0x03) of Torque Enable (64)
{
    gs_packet(0xFE, 0x03, 3);
    gs_put(64);
    gs_put(0);
    gs_put(on);
    gs_end();
}

static void gs_send(const uint16_t* row)  // Sync Write (0x83) of Goal Position (116, 4 bytes)
{
    gs_packet(0xFE, 0x83, 4 + 5 * GS_SERVOS);
    gs_put(116);
    gs_put(0);
    gs_put(4);
    gs_put(0);
    for (uint8_t i = 0; i < GS_SERVOS; ++i) {
        gs_put(gs_servo_ids[i]);
        gs_put((uint8_t)(row[i] & 0xFF));
        gs_put((uint8_t)(row[i] >> 8));
        gs_put(0);
        gs_put(0);
    }
    gs_end();
}
)";

QByteArray fill(QByteArray text, const std::initializer_list<std::pair<const char*, QByteArray>>& values)
{
    for (const auto& [key, value] : values)
        text.replace(key, value);
    return text;
}

}  // namespace

QByteArray arduinoSketchText(const ExportPlan& p, ExportBoard board, PwmDriver driver, QString* error)
{
    QByteArray out;
    out += exportProvenance(p, "arduino", "// ", cLineComment);
    out += "// Run it first with the robot held off the ground (docs/export.md, safety).\n\n#include <Arduino.h>\n";
    QByteArray code;
    switch (p.protocol) {
    case ExportProtocol::Pwm:
        if (driver == PwmDriver::Servo) {
            out += "#include <Servo.h>\n";
            code = kServoDriver;
        } else {
            out += "#include <Wire.h>\n";
            code = fill(kPca9685Driver, {{"@ADDRESS@", "0x" + QByteArray::number(kPca9685Address, 16).toUpper()},
                                         {"@PRESCALE@", QByteArray::number(kPca9685Prescale)}});
        }
        break;
    case ExportProtocol::Dxl1:
    case ExportProtocol::Dxl2: {
        const bool v1 = p.protocol == ExportProtocol::Dxl1;
        code = fill(QByteArray(kDxlPort) + (v1 ? kDxl1 : kDxl2) + kDxlCommon,
                    {{"@VERSION_SHORT@", v1 ? "1" : "2"},
                     {"@VERSION@", v1 ? "1.0" : "2.0"},
                     {"@PORT@", board == ExportBoard::Mega ? "Serial1" : "Serial"},
                     {"@BAUD@", QByteArray::number(protocolDefaultBaud(linkProtocolOf(p.protocol)))}});
        break;
    }
    case ExportProtocol::Ssc32:
    case ExportProtocol::Maestro:
        if (error)
            *error = QStringLiteral("--format arduino drives pwm (Servo or PCA9685), dxl1 and dxl2 servos, not %1 "
                                    "(stream it, or --format maestro-script for a Maestro)")
                         .arg(enumName(p.protocol, kExportProtocolNames));
        return {};
    }
    out += '\n' + cHeaderText(p, false);
    out += code;
    out += fill(kPlayer, {{"@ESTOP@", QByteArray::number(kEstopPin)}, {"@LOOPS@", QByteArray::number(p.loops)}});
    return out;
}

}  // namespace gs
