// gaitswarm-cli end to end through QProcess: JSON parsed and checked, exit codes, help.

#include "support/analyticik.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <numbers>

namespace {
const QString kCli = QStringLiteral(GAITSWARM_CLI);
const QString kArm = QStringLiteral(GAITSWARM_TEST_DATA "/arm.json");

struct Run {
    int code = -1;
    QByteArray out, err;
};

Run cli(const QStringList& args)
{
    QProcess p;
    p.start(kCli, args);
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(), p.readAllStandardError()};
}

QJsonObject json(const Run& r)
{
    QJsonParseError e;
    const QJsonDocument d = QJsonDocument::fromJson(r.out, &e);
    if (e.error != QJsonParseError::NoError || !d.isObject())
        qWarning("not one JSON object: %s", r.out.constData());
    return d.object();
}

Eigen::Vector2d vec(const QJsonValue& v) { return {v.toArray().at(0).toDouble(), v.toArray().at(1).toDouble()}; }
}  // namespace

class TestCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void solvesAChainAndPrintsJson()
    {
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--robot"), kArm, QStringLiteral("--target"),
                           QStringLiteral("0.25,0.3"), QStringLiteral("--json"), QStringLiteral("--seed"), QStringLiteral("5")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QLatin1String("status")).toString(), QStringLiteral("converged"));
        for (const char* key : {"status", "angles_deg", "point", "target", "residual_m", "iterations", "evaluations", "time_ms"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        const QJsonArray angles = o.value(QLatin1String("angles_deg")).toArray();
        QCOMPARE(angles.size(), 2);
        // Independent truth: closed-form FK of the printed angles lands on the target.
        const double d2r = std::numbers::pi / 180.0;
        const Eigen::Vector2d tip = gs::test::twoLinkTip(0.3, 0.2, angles[0].toDouble() * d2r, angles[1].toDouble() * d2r);
        QVERIFY((tip - Eigen::Vector2d(0.25, 0.3)).norm() <= 1e-6);
        QVERIFY((vec(o.value(QLatin1String("point"))) - tip).norm() < 1e-9);
        QCOMPARE(vec(o.value(QLatin1String("target"))), Eigen::Vector2d(0.25, 0.3));
        QVERIFY(o.value(QLatin1String("residual_m")).toDouble() <= 1e-6);
        QVERIFY(o.value(QLatin1String("evaluations")).toDouble() > 0);
        QVERIFY(o.value(QLatin1String("time_ms")).toDouble() >= 0);
        QVERIFY(std::abs(angles[1].toDouble()) <= 150.0);
        // Deterministic: the same seed prints the same angles.
        const Run again = cli({QStringLiteral("solve"), QStringLiteral("--robot"), kArm, QStringLiteral("--target"),
                               QStringLiteral("0.25,0.3"), QStringLiteral("--json"), QStringLiteral("--seed"), QStringLiteral("5")});
        QCOMPARE(json(again).value(QLatin1String("angles_deg")), o.value(QLatin1String("angles_deg")));
    }

    void unreachableExitsOneWithTheBestEffort()
    {
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--robot"), kArm, QStringLiteral("--target"),
                           QStringLiteral("0.6,0.8"), QStringLiteral("--json")});
        QCOMPARE(r.code, 1);
        const QJsonObject o = json(r);
        QVERIFY(o.value(QLatin1String("status")).toString() != QLatin1String("converged"));
        QVERIFY(std::abs(o.value(QLatin1String("residual_m")).toDouble() - 0.5) <= 1e-6);  // |t| = 1.0, reach 0.5
    }

    void defaultRobotWorksWithoutAFile()
    {
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--target"), QStringLiteral("0.04,0.01"), QStringLiteral("--json")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QLatin1String("angles_deg")).toArray().size(), 6);
        QCOMPARE(o.value(QLatin1String("point_name")).toString(), QStringLiteral("swing_foot"));
        const Run text = cli({QStringLiteral("solve"), QStringLiteral("--target"), QStringLiteral("0.04,0.01")});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("status      converged"));
        const Run demo = cli({QStringLiteral("demo")});
        QVERIFY2(demo.code == 0, demo.out.constData());
    }

    void badInputExitsTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString s = QStringLiteral("solve");
        QTest::addRow("target not a number") << QStringList{s, QStringLiteral("--target"), QStringLiteral("1,x")} << "--target 1,x: not a finite number pair";
        QTest::addRow("target one value") << QStringList{s, QStringLiteral("--target"), QStringLiteral("1")} << "expected X,Y";
        QTest::addRow("no target") << QStringList{s} << "nothing to solve";
        QTest::addRow("unknown topology") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"), QStringLiteral("--topology"), QStringLiteral("star")} << "--topology star";
        QTest::addRow("unknown point") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"), QStringLiteral("--point"), QStringLiteral("nose")} << "unknown point \"nose\"";
        QTest::addRow("zero particles") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"), QStringLiteral("--particles"), QStringLiteral("0")} << "--particles 0: must lie in [1,";
        QTest::addRow("c1 out of range") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"), QStringLiteral("--c1"), QStringLiteral("9")} << "c1 = 9";
        QTest::addRow("negative tolerance") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"), QStringLiteral("--tolerance"), QStringLiteral("-1")} << "tolerance = -1";
        QTest::addRow("missing robot file") << QStringList{s, QStringLiteral("--robot"), QStringLiteral("/no/robot.json"), QStringLiteral("--target"), QStringLiteral("0.1,0.1")} << "/no/robot.json: cannot read";
        QTest::addRow("unknown command") << QStringList{QStringLiteral("fly")} << "unknown command \"fly\"";
    }
    void badInputExitsTwo()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
        QVERIFY(r.out.isEmpty());
    }

    void badRobotFileNamesFileAndPath()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format":"gaitswarm-robot","version":1,"name":"x","type":"chain","links":[{"length":-1,"mass":0,"joint":{"name":"a","min_deg":0,"max_deg":1}}]})");
        f.close();
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--robot"), path, QStringLiteral("--target"), QStringLiteral("0.1,0")});
        QCOMPARE(r.code, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(path + QStringLiteral(": links[0].length = -1: must be > 0")), r.err.constData());
    }

    void helpDocumentsEveryOption()
    {
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--help")});
        QCOMPARE(r.code, 0);
        for (const char* option : {"--robot", "--point", "--target", "--com", "--stance", "--particles", "--iterations",
                                   "--inertia", "--c1", "--c2", "--vmax", "--topology", "--neighbours", "--bounds",
                                   "--tolerance", "--stall", "--restarts", "--time-budget", "--no-refine", "--seed", "--json"})
            QVERIFY2(r.out.contains(option), option);
        QVERIFY(r.out.contains("Exit codes"));
        QCOMPARE(cli({QStringLiteral("--help")}).code, 0);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
