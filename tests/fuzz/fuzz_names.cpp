// libFuzzer target: names into every code generator (tests/support/codeoracle.h). The input is a name (UTF-8 when
// its first byte is even, else UTF-16 code units, lone surrogates included); it names the robot, the gait and every
// joint. Every program must be the plain names' program with other text in its comments, and the MicroPython
// module's JOINTS must read back as the names.

#include "support/codeoracle.h"

#include "fuzzsupport.h"

constexpr int kRows = 3;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size == 0)
        return 0;
    const char* bytes = reinterpret_cast<const char*>(data) + 1;
    const qsizetype n = qsizetype(size) - 1;
    const QString name =
        data[0] % 2 == 0 ? QString::fromUtf8(bytes, n) : QString(reinterpret_cast<const QChar*>(bytes), n / 2);
    // Plans of 3 rows a part: the names stand where they stand in the whole walk's programs, at a fraction of the cost.
    static const auto plain =
        gs::test::everyProgram(QStringLiteral("kit"), QStringLiteral("walk.json"), QString(), kRows);
    const auto named = gs::test::everyProgram(name, name, name, kRows);
    for (qsizetype k = 0; k < plain.size(); ++k) {
        const QString why =
            gs::test::sameProgram(plain[k].text, named[k].text, plain[k].language,
                                  plain[k].language == gs::test::CodeLanguage::Python ? "JOINTS = (" : "");
        if (!why.isEmpty())
            gs::fuzz::finding(plain[k].what, why);
    }
    const auto joints = gs::test::pythonStrings(named[2].text, "JOINTS");
    if (!joints || joints->size() != 6)
        gs::fuzz::finding("micropython", QStringLiteral("JOINTS does not read as six strings"));
    const QStringList& plainJoints = gs::test::basePlan(gs::ExportProtocol::Pwm).jointNames;
    for (qsizetype i = 0; i < joints->size(); ++i)  // an empty name leaves the joints their own (renamed())
        if (joints->at(i) != (name.isEmpty() ? plainJoints[i] : name + QString::number(i)))
            gs::fuzz::finding("micropython", QStringLiteral("JOINTS[%1] reads back as another name").arg(i));
    return 0;
}
