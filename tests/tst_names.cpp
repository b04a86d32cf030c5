// Names are data: what a name from a file may hold (robot, project and gait files, URDF), how a text from input is
// shown escaped, and every generated program held against the same program with plain names (tests/support/
// codeoracle.h). The compilers' and Python's own verdicts on the same programs are in tst_exportnames.

#include "base/fielderror.h"
#include "base/plaintext.h"
#include "export/codetext.h"
#include "io/projectfile.h"
#include "io/robotfile.h"
#include "support/codeoracle.h"
#include "urdf/urdfreader.h"

#include <QFile>
#include <QJsonDocument>
#include <QTest>

using namespace gs;
using gs::test::CodeLanguage;

namespace {

QByteArray robotJsonNamed(const QString& name)
{
    QJsonObject o = robotToJson(defaultRobot());
    o.insert(QStringLiteral("name"), name);
    return QJsonDocument(o).toJson();
}

}  // namespace

class TestNames : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void escapesShowWhatIsThere_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("shown");
        QTest::addRow("plain") << QStringLiteral("left_knee") << QStringLiteral("left_knee");
        QTest::addRow("LF CR TAB") << QStringLiteral("a\nb\rc\td") << QStringLiteral("a\\nb\\rc\\td");
        QTest::addRow("ESC BEL DEL") << QStringLiteral("\x1b[31m\x07\x7f") << QStringLiteral("\\x1b[31m\\x07\\x7f");
        QTest::addRow("C1 CSI") << QStringLiteral("\u009b") << QStringLiteral("\\x9b");
        QTest::addRow("NUL") << QString::fromUtf16(u"a\0b", 3) << QStringLiteral("a\\x00b");
        QTest::addRow("line separators") << QStringLiteral("\u2028\u2029") << QStringLiteral("\\u2028\\u2029");
        QTest::addRow("bidi and zero width") << QStringLiteral("\u202e\u200b") << QStringLiteral("\\u202e\\u200b");
        QTest::addRow("backslash doubled") << QStringLiteral("a\\nb") << QStringLiteral("a\\\\nb");
        QTest::addRow("lone surrogate") << QString(QChar(0xD800)) << QStringLiteral("\\ud800");
        QTest::addRow("noncharacter") << QString(QChar(0xFFFF)) << QStringLiteral("\\uffff");
        QTest::addRow("letters and emoji kept")
            << QStringLiteral("ロボット 🤖 é") << QStringLiteral("ロボット 🤖 é");
        QTest::addRow("astral format character")
            << QString::fromUcs4(U"\U000E0001", 1) << QStringLiteral("\\U000e0001");
    }
    void escapesShowWhatIsThere()
    {
        QFETCH(QString, text);
        QFETCH(QString, shown);
        QCOMPARE(escapeUnprintable(text), shown);
        QCOMPARE(firstUnprintable(text) < 0, text == shown || text.contains(u'\\'));
        // Messages quote with the same escapes.
        if (!text.contains(u'"') && text.size() <= 80)
            QCOMPARE(formatText(text), u'"' + shown + u'"');
    }

    void aNameIsPrintableText()
    {
        QVERIFY(nameProblem(QStringLiteral("GS-6 kit biped (AX-12A)")).isEmpty());
        QVERIFY(nameProblem(QString(kMaxNameLength, u'x')).isEmpty());
        QCOMPARE(nameProblem(QString(kMaxNameLength + 1, u'x')),
                 QStringLiteral("a name is at most 256 characters: this one has 257"));
        QCOMPARE(nameProblem(QStringLiteral("kit\n#error")),
                 QStringLiteral("a name is printable text: this one holds a control character (\\n, character 4)"));
    }

    void robotFilesRefuseUnprintableNames_data()
    {
        QTest::addColumn<QString>("name");
        for (const auto& [tag, name] : test::hostileNames())
            if (firstUnprintable(name) >= 0 || name.size() > kMaxNameLength)
                QTest::addRow("%s", tag) << name;
    }
    void robotFilesRefuseUnprintableNames()
    {
        QFETCH(QString, name);
        const RobotLoad l = parseRobot(robotJsonNamed(name), QStringLiteral("kit.json"));
        QVERIFY(!l.robot);
        QVERIFY2(l.error.startsWith(QStringLiteral("kit.json: name = \"")), qPrintable(l.error));
        QVERIFY2(l.error.contains(QStringLiteral("a name is")), qPrintable(l.error));
        QCOMPARE(firstUnprintable(l.error), -1);  // the message itself shows the name escaped
    }

    void everyNameOfEveryFileIsChecked_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("path");
        const QByteArray robot = QJsonDocument(robotToJson(defaultRobot())).toJson(QJsonDocument::Compact);
        QByteArray calibration = robot;
        calibration.replace("\"joint\":\"left_hip\"", "\"joint\":\"left_hip\\u001b[2J\"");
        QTest::addRow("a calibration row's joint") << calibration << QStringLiteral("calibration[0].joint");
        QByteArray source = robot;
        source.replace("\"source\":\"", "\"source\":\"\\u001b]0;x\\u0007");
        QTest::addRow("the source's escape sequence") << source << QStringLiteral("source");
        QTest::addRow("a chain's joint")
            << QByteArray(
                   R"({"format":"gaitswarm-robot","version":1,"name":"arm","type":"chain","base":[0,0],)"
                   R"("links":[{"length":0.1,"mass":0.1,"joint":{"name":"j\u20281","min_deg":-90,"max_deg":90}}]})")
            << QStringLiteral("links[0].joint.name");
    }
    void everyNameOfEveryFileIsChecked()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, path);
        QVERIFY(json.contains("\\u"));
        const RobotLoad l = parseRobot(json, QStringLiteral("r.json"));
        QVERIFY(!l.robot);
        QVERIFY2(l.error.startsWith(QStringLiteral("r.json: ") + path + QStringLiteral(" = ")), qPrintable(l.error));
        QCOMPARE(firstUnprintable(l.error), -1);
    }

    void aSourceKeepsItsLineBreaks()
    {
        RobotDescription r = defaultRobot();
        r.source = QStringLiteral("measured by hand\n\tthigh 75 mm");
        const RobotLoad l = parseRobot(QJsonDocument(robotToJson(r)).toJson(), QStringLiteral("r.json"));
        QVERIFY2(l.robot, qPrintable(l.error));
        QCOMPARE(l.robot->source, r.source);
    }

    void projectNamesAndEmbeddedRobotsAreChecked()
    {
        QJsonObject p = projectToJson(defaultProject());
        p.insert(QStringLiteral("name"), QStringLiteral("walk\u0007"));
        ProjectLoad l = parseProject(QJsonDocument(p).toJson(), QStringLiteral("p.json"));
        QVERIFY(!l.project);
        QVERIFY2(l.error.startsWith(QStringLiteral("p.json: name = \"walk\\x07\": a name is")), qPrintable(l.error));

        p = projectToJson(defaultProject());
        p.insert(QStringLiteral("robot"), QJsonDocument::fromJson(robotJsonNamed(QStringLiteral("kit\n#x"))).object());
        l = parseProject(QJsonDocument(p).toJson(), QStringLiteral("p.json"));
        QVERIFY(!l.project);
        QVERIFY2(l.error.contains(QStringLiteral("robot.name = \"kit\\n#x\"")), qPrintable(l.error));
    }

    void urdfNamesAreRefusedWithTheirElement_data()
    {
        QTest::addColumn<QByteArray>("from");
        QTest::addColumn<QByteArray>("to");
        QTest::addColumn<QString>("message");
        QTest::addRow("robot") << QByteArray("<robot name=\"") << QByteArray("<robot name=\"kit&#10;#error x ")
                               << QStringLiteral("<robot name=\"kit\\n#error x ");
        // XML 1.0 has no ESC or BEL (&#27; is malformed XML), but tabs, NEL and every format character.
        QTest::addRow("link") << QByteArray("\"pelvis\"") << QByteArray("\"pel&#9;vis&#x85;&#x202E;\"")
                              << QStringLiteral("<link name=\"pel\\tvis\\x85\\u202e\"");
        QTest::addRow("joint") << QByteArray("<joint name=\"") << QByteArray("<joint name=\"&#x2028;")
                               << QStringLiteral("<joint name=\"\\u2028");
    }
    void urdfNamesAreRefusedWithTheirElement()
    {
        QFETCH(QByteArray, from);
        QFETCH(QByteArray, to);
        QFETCH(QString, message);
        QFile f(QStringLiteral(GAITSWARM_TEST_DATA "/urdf/planar6.urdf"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        QVERIFY(parseUrdf(text, QStringLiteral("kit.urdf")).robot);
        QVERIFY(text.contains(from));
        text.replace(from, to);  // every place: a link is named where it is and where joints refer to it
        const UrdfRead r = parseUrdf(text, QStringLiteral("kit.urdf"));
        QVERIFY(!r.robot);
        QVERIFY2(r.error.startsWith(QStringLiteral("kit.urdf: ") + message), qPrintable(r.error));
        QVERIFY2(r.error.contains(QStringLiteral("a name is printable text")), qPrintable(r.error));
        QCOMPARE(firstUnprintable(r.error), -1);
    }

    void programsAreTheSameForEveryName_data()
    {
        QTest::addColumn<QString>("name");
        for (const auto& [tag, name] : test::hostileNames())
            QTest::addRow("%s", tag) << name;
    }
    void programsAreTheSameForEveryName()
    {
        QFETCH(QString, name);
        const auto plain = test::everyProgram(QStringLiteral("kit"), QStringLiteral("walk.json"), QString());
        const auto named = test::everyProgram(name, name, name);
        QCOMPARE(named.size(), plain.size());
        for (qsizetype k = 0; k < plain.size(); ++k) {
            QVERIFY2(!plain[k].text.isEmpty(), plain[k].what);
            const QString why = test::sameProgram(plain[k].text, named[k].text, plain[k].language,
                                                  plain[k].language == CodeLanguage::Python ? "JOINTS = (" : "");
            QVERIFY2(why.isEmpty(), qPrintable(QStringLiteral("%1: %2").arg(plain[k].what, why)));
        }
        // The module's joint names are string literals: they read back as the names, exactly.
        const auto joints = test::pythonStrings(named[2].text, "JOINTS");
        QVERIFY(joints);
        QCOMPARE(joints->size(), 6);
        for (qsizetype i = 0; i < joints->size(); ++i)
            QCOMPARE(joints->at(i), name + QString::number(i));
        QVERIFY(named[2].text.startsWith(kPythonEncodingLine));
    }

    void theOracleFindsAnInjection()
    {
        // The oracle is held against the generators as they were: a name written raw into each place.
        const QByteArray plain = test::everyProgram(QStringLiteral("kit"), QString(), QString())[0].text;
        QByteArray raw = plain;
        raw.replace("\"kit\"", "\"kit\n#error injected\"");
        QVERIFY(!test::sameProgram(plain, raw, CodeLanguage::C).isEmpty());
        raw = plain;
        raw.replace("\"kit\"", "\"kit\\\"");
        QVERIFY(test::sameProgram(plain, raw, CodeLanguage::C).isEmpty());  // a backslash mid-line is harmless
        raw = plain;
        raw.replace("left_knee, ", "left_knee\\\n, ");
        QVERIFY(!test::sameProgram(plain, raw, CodeLanguage::C).isEmpty());
        QVERIFY(!test::pythonStrings("\nJOINTS = (\"a\" + b, )\n", "JOINTS"));
        QCOMPARE(*test::pythonStrings("\nJOINTS = (\"a\\x1b\\u2028\\\"\", \"\\U0001f916\", )\n", "JOINTS"),
                 (QStringList{QStringLiteral("a\x1b\u2028\""), QStringLiteral("🤖")}));
    }

    void commentEscapesEndSafely()
    {
        QCOMPARE(cLineComment(QStringLiteral("kit\\")), QByteArray("kit\\x5c"));
        QCOMPARE(cLineComment(QStringLiteral("a?\?/b?\?\?")), QByteArray("a?\\x3f/b?\\x3f?"));
        QCOMPARE(cLineComment(QStringLiteral("*/\n")), QByteArray("*/\\n"));
        QCOMPARE(pythonComment(QStringLiteral("a\nb")), QByteArray("a\\nb"));
        QCOMPARE(pythonString(QStringLiteral("a\"\\\n")), QByteArray("\"a\\\"\\\\\\n\""));
        QCOMPARE(maestroComment(QStringLiteral("é\n")), QByteArray("\\u00e9\\n"));
    }
};

QTEST_GUILESS_MAIN(TestNames)
#include "tst_names.moc"
