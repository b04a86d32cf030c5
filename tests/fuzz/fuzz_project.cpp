// libFuzzer target: the project file reader. Whatever it accepts must write and read back to the same project.

#include "fuzzsupport.h"
#include "io/projectfile.h"

#include <QJsonDocument>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray in = QByteArray::fromRawData(reinterpret_cast<const char*>(data), qsizetype(size));
    const gs::ProjectLoad first = gs::parseProject(in, QStringLiteral("fuzz.json"));
    if (!first.project) {
        if (first.error.isEmpty())
            gs::fuzz::finding("project", QStringLiteral("refused without a message"));
        return 0;
    }
    const QJsonObject written = gs::projectToJson(*first.project);
    const gs::ProjectLoad second = gs::parseProject(QJsonDocument(written).toJson(), QStringLiteral("again.json"));
    if (!second.project)
        gs::fuzz::finding("project: what the writer wrote is refused", second.error);
    gs::fuzz::requireSame(written, gs::projectToJson(*second.project), "project");
    return 0;
}
