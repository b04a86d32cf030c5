// libFuzzer target: the gait JSON reader (with its cross-check). Whatever it accepts must write and read back to
// the same gait, and the CSV writer must take it.

#include "fuzzsupport.h"
#include "io/gaitfile.h"

#include <QJsonDocument>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray in = QByteArray::fromRawData(reinterpret_cast<const char*>(data), qsizetype(size));
    const gs::GaitLoad first = gs::parseGaitJson(in, QStringLiteral("fuzz.json"));
    if (!first.gait) {
        if (first.error.isEmpty())
            gs::fuzz::finding("gait", QStringLiteral("refused without a message"));
        return 0;
    }
    const QJsonObject written = gs::gaitToJson(*first.gait);
    const gs::GaitLoad second = gs::parseGaitJson(QJsonDocument(written).toJson(), QStringLiteral("again.json"));
    if (!second.gait)
        gs::fuzz::finding("gait: what the writer wrote is refused", second.error);
    gs::fuzz::requireSame(written, gs::gaitToJson(*second.gait), "gait");
    if (gs::gaitToCsv(*first.gait).count('\n') != qsizetype(first.gait->frames.size()) + 1)
        gs::fuzz::finding("gait", QStringLiteral("the CSV does not hold one row a frame"));
    return 0;
}
