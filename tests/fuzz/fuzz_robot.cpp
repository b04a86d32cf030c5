// libFuzzer target: the robot file reader. Whatever it accepts must write and read back to the same robot.

#include "fuzzsupport.h"
#include "io/robotfile.h"

#include <QJsonDocument>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray in = QByteArray::fromRawData(reinterpret_cast<const char*>(data), qsizetype(size));
    const gs::RobotLoad first = gs::parseRobot(in, QStringLiteral("fuzz.json"));
    if (!first.robot) {
        if (first.error.isEmpty())
            gs::fuzz::finding("robot", QStringLiteral("refused without a message"));
        return 0;
    }
    const QJsonObject written = gs::robotToJson(*first.robot);
    const gs::RobotLoad second = gs::parseRobot(QJsonDocument(written).toJson(), QStringLiteral("again.json"));
    if (!second.robot)
        gs::fuzz::finding("robot: what the writer wrote is refused", second.error);
    gs::fuzz::requireSame(written, gs::robotToJson(*second.robot), "robot");
    return 0;
}
