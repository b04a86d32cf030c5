// gaitswarm-cli end to end through QProcess: JSON parsed and checked, exit codes, help.

#include "support/analyticik.h"
#include "support/clilink.h"
#include "support/clirun.h"
#include "support/fakeservo.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <numbers>

namespace {
const QString kCli = QStringLiteral(GAITSWARM_CLI);
const QString kArm = QStringLiteral(GAITSWARM_TEST_DATA "/arm.json");

Run cli(const QStringList& args) { return runProgram(kCli, args); }

Eigen::Vector2d vec(const QJsonValue& v) { return {v.toArray().at(0).toDouble(), v.toArray().at(1).toDouble()}; }
}  // namespace

class TestCli : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void solvesAChainAndPrintsJson()
    {
        const Run r =
            cli({QStringLiteral("solve"), QStringLiteral("--robot"), kArm, QStringLiteral("--target"),
                 QStringLiteral("0.25,0.3"), QStringLiteral("--json"), QStringLiteral("--seed"), QStringLiteral("5")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QLatin1String("status")).toString(), QStringLiteral("converged"));
        for (const char* key :
             {"status", "angles_deg", "point", "target", "residual_m", "iterations", "evaluations", "time_ms"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
        const QJsonArray angles = o.value(QLatin1String("angles_deg")).toArray();
        QCOMPARE(angles.size(), 2);
        // Independent truth: closed-form FK of the printed angles lands on the target.
        const double d2r = std::numbers::pi / 180.0;
        const Eigen::Vector2d tip =
            gs::test::twoLinkTip(0.3, 0.2, angles[0].toDouble() * d2r, angles[1].toDouble() * d2r);
        QVERIFY((tip - Eigen::Vector2d(0.25, 0.3)).norm() <= 1e-6);
        QVERIFY((vec(o.value(QLatin1String("point"))) - tip).norm() < 1e-9);
        QCOMPARE(vec(o.value(QLatin1String("target"))), Eigen::Vector2d(0.25, 0.3));
        QVERIFY(o.value(QLatin1String("residual_m")).toDouble() <= 1e-6);
        QVERIFY(o.value(QLatin1String("evaluations")).toDouble() > 0);
        QVERIFY(o.value(QLatin1String("time_ms")).toDouble() >= 0);
        QVERIFY(std::abs(angles[1].toDouble()) <= 150.0);
        // Deterministic: the same seed prints the same angles.
        const Run again =
            cli({QStringLiteral("solve"), QStringLiteral("--robot"), kArm, QStringLiteral("--target"),
                 QStringLiteral("0.25,0.3"), QStringLiteral("--json"), QStringLiteral("--seed"), QStringLiteral("5")});
        QCOMPARE(json(again).value(QLatin1String("angles_deg")), o.value(QLatin1String("angles_deg")));
    }

    void unreachableExitsOneWithTheBestEffort()
    {
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--robot"), kArm, QStringLiteral("--target"),
                           QStringLiteral("0.6,0.8"), QStringLiteral("--json")});
        QCOMPARE(r.code, 1);
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QLatin1String("status")).toString(), QStringLiteral("unreachable"));
        QVERIFY(std::abs(o.value(QLatin1String("residual_m")).toDouble() - 0.5) <= 1e-9);  // |t| = 1.0, reach 0.5
        QVERIFY(std::abs(o.value(QLatin1String("unreachable_by_m")).toDouble() - 0.5) <= 1e-9);
        QVERIFY(o.value(QLatin1String("message")).toString().contains(QLatin1String("beyond")));
        const Run text = cli({QStringLiteral("solve"), QStringLiteral("--robot"), kArm, QStringLiteral("--target"),
                              QStringLiteral("0.6,0.8")});
        QCOMPARE(text.code, 1);
        QVERIFY2(text.out.contains("status      unreachable\nunreachable tip: the target is 1 m from the base"),
                 text.out.constData());
    }

    void defaultRobotWorksWithoutAFile()
    {
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--target"), QStringLiteral("0.04,0.01"),
                           QStringLiteral("--json")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = json(r);
        QCOMPARE(o.value(QLatin1String("angles_deg")).toArray().size(), 6);
        QCOMPARE(o.value(QLatin1String("point_name")).toString(), QStringLiteral("swing_foot"));
        const Run text = cli({QStringLiteral("solve"), QStringLiteral("--target"), QStringLiteral("0.04,0.01")});
        QCOMPARE(text.code, 0);
        QVERIFY(text.out.contains("status      converged"));
        // Angle goals: the swing sole level and the torso upright, as well as the foot on target.
        const Run level = cli({QStringLiteral("solve"), QStringLiteral("--target"), QStringLiteral("0.04,0.01"),
                               QStringLiteral("--angle"), QStringLiteral("swing_sole=0"), QStringLiteral("--angle"),
                               QStringLiteral("torso_pitch=-5"), QStringLiteral("--json")});
        QVERIFY2(level.code == 0, level.err.constData());
        const QJsonObject lo = json(level);
        QVERIFY(lo.value(QLatin1String("angle_residual_deg")).toDouble() <= 1e-4 * 180 / M_PI);
        const Run badAngle = cli({QStringLiteral("solve"), QStringLiteral("--target"), QStringLiteral("0.04,0.01"),
                                  QStringLiteral("--angle"), QStringLiteral("nose=3")});
        QCOMPARE(badAngle.code, 2);
        QVERIFY2(badAngle.err.contains("unknown angle \"nose\""), badAngle.err.constData());
        const Run demo = cli({QStringLiteral("demo")});
        QVERIFY2(demo.code == 0, demo.out.constData());
    }

    void badInputExitsTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString s = QStringLiteral("solve");
        QTest::addRow("target not a number") << QStringList{s, QStringLiteral("--target"), QStringLiteral("1,x")}
                                             << "--target 1,x: not a finite number pair";
        QTest::addRow("target one value")
            << QStringList{s, QStringLiteral("--target"), QStringLiteral("1")} << "expected X,Y";
        QTest::addRow("no target") << QStringList{s} << "nothing to solve";
        QTest::addRow("unknown topology") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"),
                                                         QStringLiteral("--topology"), QStringLiteral("star")}
                                          << "--topology star";
        QTest::addRow("unknown point") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"),
                                                      QStringLiteral("--point"), QStringLiteral("nose")}
                                       << "unknown point \"nose\"";
        QTest::addRow("zero particles") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"),
                                                       QStringLiteral("--particles"), QStringLiteral("0")}
                                        << "--particles 0: must lie in [1,";
        QTest::addRow("c1 out of range") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"),
                                                        QStringLiteral("--c1"), QStringLiteral("9")}
                                         << "c1 = 9";
        QTest::addRow("negative tolerance") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"),
                                                           QStringLiteral("--tolerance"), QStringLiteral("-1")}
                                            << "pso.tolerance_m = -1";
        QTest::addRow("missing robot file")
            << QStringList{s, QStringLiteral("--robot"), QStringLiteral("/no/robot.json"), QStringLiteral("--target"),
                           QStringLiteral("0.1,0.1")}
            << "/no/robot.json: cannot read";
        QTest::addRow("unknown command") << QStringList{QStringLiteral("fly")} << "unknown command \"fly\"";
        QTest::addRow("seed beyond 2^53") << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"),
                                                         QStringLiteral("--seed"), QStringLiteral("18014398509481985")}
                                          << "--seed 18014398509481985: must lie in [0, 9007199254740992]";
        QTest::addRow("target far away") << QStringList{s, QStringLiteral("--target"), QStringLiteral("1e200,0")}
                                         << "must lie within 1000 m";
        QTest::addRow("inertia name in capitals")
            << QStringList{s, QStringLiteral("--target"), QStringLiteral("0.1,0.1"), QStringLiteral("--inertia"),
                           QStringLiteral("Linear")}
            << "--inertia Linear: expected a number, linear or constriction";
        QTest::addRow("unknown option") << QStringList{s, QStringLiteral("--targte"), QStringLiteral("0.1,0.1")}
                                        << "Unknown option 'targte'";
        QTest::addRow("option without value")
            << QStringList{s, QStringLiteral("--target")} << "Missing value after '--target'";
    }
    void badInputExitsTwo()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        QTemporaryDir dir;  // outputs named @TMP@/... land here: bad input must write nothing
        for (QString& a : args)
            a.replace(QLatin1String("@TMP@"), dir.path());
        message.replace(QLatin1String("@TMP@"), dir.path());
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
        QVERIFY(r.out.isEmpty());
        QVERIFY(QDir(dir.path()).isEmpty());
    }

    void angleOnlyGoal()
    {
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--robot"), kArm, QStringLiteral("--angle"),
                           QStringLiteral("elbow_abs=30"), QStringLiteral("--json")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = json(r);
        QVERIFY(o.value(QLatin1String("point")).isNull());
        const QJsonArray a = o.value(QLatin1String("angles_deg")).toArray();
        QVERIFY(std::abs(a[0].toDouble() + a[1].toDouble() - 30.0) <= 1e-4 * 180 / M_PI);  // elbow_abs = q1 + q2
    }

    void masslessRobotExitsTwo()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("massless.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format":"gaitswarm-robot","version":1,"name":"ghost","type":"biped",
            "torso":{"length":0.12,"mass":0,"com":0.05},"thigh":{"length":0.075,"mass":0,"com":0.03},
            "shank":{"length":0.075,"mass":0,"com":0.04},
            "foot":{"ankle_height":0.033,"heel":0.035,"toe":0.065,"mass":0,"com":[0.01,0.01]},
            "joints":{"hip":{"min_deg":-60,"max_deg":90},"knee":{"min_deg":-130,"max_deg":0},"ankle":{"min_deg":-60,"max_deg":60}}})");
        f.close();
        const Run r = cli({QStringLiteral("gait"), QStringLiteral("--robot"), path, QStringLiteral("--out"),
                           dir.filePath(QStringLiteral("g.csv"))});
        QCOMPARE(r.code, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(
                     path + QStringLiteral(": torso.mass = 0: a biped's body must weigh at least")),
                 r.err.constData());
    }

    void badRobotFileNamesFileAndPath()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            R"({"format":"gaitswarm-robot","version":1,"name":"x","type":"chain","links":[{"length":-1,"mass":0,"joint":{"name":"a","min_deg":0,"max_deg":1}}]})");
        f.close();
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--robot"), path, QStringLiteral("--target"),
                           QStringLiteral("0.1,0")});
        QCOMPARE(r.code, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(path +
                                                   QStringLiteral(": links[0].length = -1: must lie in [0.002, 10] m")),
                 r.err.constData());
    }

    void gaitWritesFilesAndReports()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("walk.csv"));
        const Run r =
            cli({QStringLiteral("gait"), QStringLiteral("--steps"), QStringLiteral("3"), QStringLiteral("--out"), csv});
        QVERIFY2(r.code == 0, r.out.constData());
        QVERIFY(r.out.contains("result      ok"));
        QVERIFY(QFile::exists(csv) && QFile::exists(csv + QStringLiteral(".quality.json")));
        const QString json = dir.filePath(QStringLiteral("walk.json"));
        const QString project = dir.filePath(QStringLiteral("walk.project.json"));
        const Run j =
            cli({QStringLiteral("gait"), QStringLiteral("--rate"), QStringLiteral("50"), QStringLiteral("--out"), json,
                 QStringLiteral("--json"), QStringLiteral("--save-project"), project});
        QCOMPARE(j.code, 0);
        // The saved project is the one used: generating from it gives the same walk.
        const QString again = dir.filePath(QStringLiteral("again.json"));
        QCOMPARE(
            cli({QStringLiteral("gait"), QStringLiteral("--project"), project, QStringLiteral("--out"), again}).code,
            0);
        QFile a(json), b(again);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QJsonObject ja = QJsonDocument::fromJson(a.readAll()).object(),
                    jb = QJsonDocument::fromJson(b.readAll()).object();
        QCOMPARE(jb.value(QLatin1String("frames")), ja.value(QLatin1String("frames")));
        QCOMPARE(jb.value(QLatin1String("gait")).toObject().value(QLatin1String("rate")).toDouble(), 50.0);
        const QJsonObject report = QJsonDocument::fromJson(j.out).object();
        QCOMPARE(report.value(QLatin1String("ok")).toBool(), true);
        QCOMPARE(report.value(QLatin1String("frames_not_converged")).toInt(), 0);
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject gait = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(gait.value(QLatin1String("format")).toString(), QStringLiteral("gaitswarm-gait"));
        QCOMPARE(gait.value(QLatin1String("frames")).toArray().size(), report.value(QLatin1String("frames")).toInt());
    }

    void gaitThatCannotConvergeIsWrittenAndFlagged()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("long.csv"));
        const Run r = cli({QStringLiteral("gait"), QStringLiteral("--steps"), QStringLiteral("2"),
                           QStringLiteral("--step-length"), QStringLiteral("0.3"), QStringLiteral("--stall"),
                           QStringLiteral("30"), QStringLiteral("--restarts"), QStringLiteral("0"),
                           QStringLiteral("--out"), csv});
        QCOMPARE(r.code, 1);
        QVERIFY(r.out.contains("FLAGGED"));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        QVERIFY(text.contains(",stalled,") || text.contains(",max_iterations,"));
        // The report says why, status by status, as the file's frames do.
        QStringList why;
        for (const char* status : {"stalled", "max_iterations"}) {
            const qsizetype n = text.count(QByteArray(",") + status + ",");
            if (n > 0)
                why << QStringLiteral("%1 %2").arg(n).arg(QLatin1String(status));
        }
        QVERIFY2(r.out.contains(QStringLiteral("(the others: %1)").arg(why.join(QStringLiteral(", "))).toUtf8()),
                 r.out.constData());
    }

    void gaitBadInputExitsTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString g = QStringLiteral("gait");
        QTest::addRow("no out") << QStringList{g} << "--out FILE.csv|FILE.json is required";
        QTest::addRow("bad suffix") << QStringList{g, QStringLiteral("--out"), QStringLiteral("@TMP@/x.txt")}
                                    << "must end in .csv or .json";
        QTest::addRow("rate") << QStringList{g, QStringLiteral("--rate"), QStringLiteral("300"),
                                             QStringLiteral("--out"), QStringLiteral("@TMP@/x.csv")}
                              << "rate = 300: must lie in [50, 200] Hz";
        QTest::addRow("steps") << QStringList{g, QStringLiteral("--steps"), QStringLiteral("-1"),
                                              QStringLiteral("--out"), QStringLiteral("@TMP@/x.csv")}
                               << "--steps -1: must lie in [1, 1000]";
        QTest::addRow("project missing") << QStringList{g, QStringLiteral("--project"), QStringLiteral("/no/p.json"),
                                                        QStringLiteral("--out"), QStringLiteral("@TMP@/x.csv")}
                                         << "/no/p.json: cannot read";
        QTest::addRow("chain robot") << QStringList{g, QStringLiteral("--robot"), kArm, QStringLiteral("--out"),
                                                    QStringLiteral("@TMP@/x.csv")}
                                     << "gaits need a biped";
        QTest::addRow("unwritable") << QStringList{g, QStringLiteral("--out"), QStringLiteral("/no/such/dir/x.csv")}
                                    << "/no/such/dir/x.csv: cannot write";
        QTest::addRow("project over the walk")
            << QStringList{g, QStringLiteral("--out"), QStringLiteral("@TMP@/same.csv"),
                           QStringLiteral("--save-project"), QStringLiteral("@TMP@/same.csv")}
            << "--save-project @TMP@/same.csv: is the same file as --out @TMP@/same.csv";
        QTest::addRow("stray word") << QStringList{g, QStringLiteral("solve"), QStringLiteral("--out"),
                                                   QStringLiteral("@TMP@/x.csv")}
                                    << "unexpected argument \"solve\"";
        QTest::addRow("gait parameter named") << QStringList{g, QStringLiteral("--step-length"), QStringLiteral("0.51"),
                                                             QStringLiteral("--out"), QStringLiteral("@TMP@/x.csv")}
                                              << "gait.step_length = 0.51: must lie in [-0.5, 0.5] m";
    }
    void gaitBadInputExitsTwo() { badInputExitsTwo(); }

    void fieldTablesInTheDocsAreTheCode()
    {
        // The docs' field tables are `fields --markdown`: a key, range or default changed in code must be changed
        // in the docs too (paste the command's output between the markers).
        const Run r = cli({QStringLiteral("fields"), QStringLiteral("--markdown")});
        QCOMPARE(r.code, 0);
        const QString generated = QString::fromUtf8(r.out);
        QString docs;
        for (const char* file : {"project-file.md", "robot-file.md", "simulation.md"}) {
            QFile f(QStringLiteral(GAITSWARM_TEST_DATA "/../../docs/") + QLatin1String(file));
            QVERIFY(f.open(QIODevice::ReadOnly));
            docs += QString::fromUtf8(f.readAll());
        }
        int blocks = 0;
        for (const char* name : {"gait", "pso", "robot", "sim.verdict"}) {
            const QString open = QStringLiteral("<!-- fields:%1 -->").arg(QLatin1String(name));
            const QString close = QStringLiteral("<!-- /fields:%1 -->").arg(QLatin1String(name));
            const auto block = [&](const QString& text) {
                const qsizetype a = text.indexOf(open), b = text.indexOf(close);
                return a < 0 || b < a ? QString() : text.mid(a, b - a);
            };
            QVERIFY2(!block(generated).isEmpty(), name);
            QCOMPARE(block(docs), block(generated));
            ++blocks;
        }
        QCOMPARE(blocks, 4);
        const Run text = cli({QStringLiteral("fields")});
        QVERIFY(text.out.contains("refine_iterations") && text.out.contains("stall_torque_nm"));
    }

    void everyProblemIsReportedOnItsOwnLine()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("three.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"format":"gaitswarm-project","version":1,"robot":"default",
            "gait":{"rate":500,"period":0},"pso":{"c1":9}})");
        f.close();
        const Run r = cli({QStringLiteral("gait"), QStringLiteral("--project"), path, QStringLiteral("--out"),
                           dir.filePath(QStringLiteral("x.csv"))});
        QCOMPARE(r.code, 2);
        const QStringList lines = QString::fromUtf8(r.err).trimmed().split(u'\n');
        QCOMPARE(lines.size(), 3);
        QCOMPARE(lines[0], QStringLiteral("gaitswarm-cli: %1: gait.period = 0: must lie in [0.1, 10] s").arg(path));
        QCOMPARE(lines[1], QStringLiteral("gaitswarm-cli: %1: gait.rate = 500: must lie in [50, 200] Hz").arg(path));
        QCOMPARE(lines[2], QStringLiteral("gaitswarm-cli: %1: pso.c1 = 9: must lie in [0, 4.5]").arg(path));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("x.csv"))));
    }

    void helpDocumentsEveryOption()
    {
        const Run r = cli({QStringLiteral("solve"), QStringLiteral("--help")});
        QCOMPARE(r.code, 0);
        for (const char* option : {"--robot",      "--point",   "--target",    "--com",   "--stance",   "--particles",
                                   "--iterations", "--inertia", "--c1",        "--c2",    "--vmax",     "--topology",
                                   "--neighbours", "--bounds",  "--tolerance", "--stall", "--restarts", "--time-budget",
                                   "--no-refine",  "--seed",    "--angle",     "--json"})
            QVERIFY2(r.out.contains(option), option);
        QVERIFY(r.out.contains("Exit codes"));
        const Run g = cli({QStringLiteral("gait"), QStringLiteral("--help")});
        QCOMPARE(g.code, 0);
        for (const char* option :
             {"--project", "--robot", "--steps", "--step-length", "--period", "--rate", "--seed", "--out",
              "--lift-height", "--com-height", "--double-support", "--json", "--save-project"})
            QVERIFY2(g.out.contains(option), option);
        QCOMPARE(cli({QStringLiteral("--help")}).code, 0);
    }

    // ---- the robot link: stream, ports, capture ------------------------------------------------------------------

    void streamDryRunPrintsEveryFrame()
    {
        QTemporaryDir dir;
        const QString robot = dir.filePath(QStringLiteral("pwm.json"));
        const QString walk = dir.filePath(QStringLiteral("walk.json"));
        QCOMPARE(gs::saveRobotFile(gs::test::pwmRobot(), robot), QString());
        const Run g =
            cli({QStringLiteral("gait"), QStringLiteral("--robot"), robot, QStringLiteral("--steps"),
                 QStringLiteral("1"), QStringLiteral("--rate"), QStringLiteral("50"), QStringLiteral("--out"), walk});
        QVERIFY2(g.code == 0, g.err.constData());
        const gs::GaitLoad gait = gs::loadGaitJson(walk);
        QVERIFY(gait.gait);
        const int n = int(gait.gait->frames.size());
        const Run r = cli({QStringLiteral("stream"), QStringLiteral("--gait"), walk, QStringLiteral("--protocol"),
                           QStringLiteral("ssc32"), QStringLiteral("--dry-run")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), n);
        for (int k = 0; k < n; ++k) {
            const QList<QByteArray> f = lines[k].split(' ');
            QCOMPARE(f[0], QByteArray::number(k * 0.02, 'f', 4));
            // The bytes: "#ch P pulse ... T20\r", pulse = 500 + servo_deg * 2000 / 180 rounded (typed here anew).
            const QByteArray bytes = QByteArray::fromHex(lines[k].mid(f[0].size() + 1).replace(' ', ""));
            QByteArray want;
            for (int j = 0; j < 6; ++j) {
                const gs::ServoCalibration c =
                    gs::test::pwmRobot().calibration[size_t(j)];  // a copy: the robot is a temporary
                const double servo = (c.offsetRad + c.direction * gait.gait->frames[size_t(k)].angles[j]) * 180 / M_PI;
                want +=
                    "#" + QByteArray::number(j) + "P" + QByteArray::number(int(std::round(500 + servo * 2000 / 180)));
            }
            QCOMPARE(bytes, want + "T20\r");
        }
        QVERIFY(r.err.contains("dry run: " + QByteArray::number(n) + " frames, 0 held, 0 slowed"));
        // Twice as fast, twice over: 2n lines 10 ms apart; the text protocol's own t agrees.
        const Run t = cli({QStringLiteral("stream"), QStringLiteral("--gait"), walk, QStringLiteral("--protocol"),
                           QStringLiteral("text"), QStringLiteral("--dry-run"), QStringLiteral("--speed"),
                           QStringLiteral("2"), QStringLiteral("--loop"), QStringLiteral("2")});
        QVERIFY2(t.code == 0, t.err.constData());
        const QList<QByteArray> tl = t.out.trimmed().split('\n');
        QCOMPARE(tl.size(), 2 * n);
        const QByteArray last = QByteArray::fromHex(tl.last().mid(tl.last().indexOf(' ') + 1).replace(' ', ""));
        QVERIFY2(last.startsWith(QByteArray::number((2 * n - 1) * 0.01, 'f', 4) + ","), last.constData());
        QVERIFY(tl.last().startsWith(QByteArray::number((2 * n - 1) * 0.01, 'f', 4) + " "));
    }

    void streamTheBuiltInRobotOverDynamixel1()
    {
        // The built-in robot is AX-12A servos centred at 150 degrees: its walk streams as protocol 1.0 Sync Writes.
        QTemporaryDir dir;
        const QString walk = dir.filePath(QStringLiteral("walk.json"));
        QCOMPARE(
            cli({QStringLiteral("gait"), QStringLiteral("--steps"), QStringLiteral("1"), QStringLiteral("--out"), walk})
                .code,
            0);
        const gs::GaitLoad gait = gs::loadGaitJson(walk);
        QVERIFY(gait.gait);
        const Run r = cli({QStringLiteral("stream"), QStringLiteral("--gait"), walk, QStringLiteral("--protocol"),
                           QStringLiteral("dxl1"), QStringLiteral("--dry-run")});
        QVERIFY2(r.code == 0, r.err.constData());
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), int(gait.gait->frames.size()));
        for (const int k : {0, int(lines.size()) / 2, int(lines.size()) - 1}) {
            const QByteArray& line = lines[k];
            const QByteArray bytes = QByteArray::fromHex(line.mid(line.indexOf(' ') + 1).replace(' ', ""));
            // Sync Write of Goal Position (address 30, 2 bytes) to IDs 1..6, typed here from the protocol 1.0 manual:
            // FF FF FE LEN 83 1E 02 (ID L H)x6 CHK, LEN = 6 x 3 + 4, CHK = ~(sum from the ID on).
            QByteArray want = QByteArray::fromHex("fffffe16831e02");
            for (int j = 0; j < 6; ++j) {
                const gs::ServoCalibration& c = gait.gait->robot.calibration[size_t(j)];
                const double servo = (c.offsetRad + c.direction * gait.gait->frames[size_t(k)].angles[j]) * 180 / M_PI;
                const int counts = int(std::lround(servo * 1023.0 / 300.0));
                want += char(c.servoId);
                want += char(counts & 0xff);
                want += char(counts >> 8);
            }
            unsigned sum = 0;
            for (qsizetype i = 2; i < want.size(); ++i)
                sum += quint8(want[i]);
            want += char(~sum & 0xff);
            QCOMPARE(bytes.toHex(' '), want.toHex(' '));
        }
    }

    void streamBadInputExitsTwo_data()
    {
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<QString>("message");
        QTest::addRow("no gait") << QStringList{QStringLiteral("--gait=")} << QStringLiteral("cannot");
        QTest::addRow("no port") << QStringList{QStringLiteral("--protocol"), QStringLiteral("text")}
                                 << QStringLiteral("--port PATH is required");
        QTest::addRow("bad protocol") << QStringList{QStringLiteral("--protocol"), QStringLiteral("dmx"),
                                                     QStringLiteral("--dry-run")}
                                      << QStringLiteral("--protocol dmx: expected ssc32, dxl1, dxl2, maestro, text");
        QTest::addRow("no protocol") << QStringList{QStringLiteral("--dry-run")} << QStringLiteral("--protocol");
        QTest::addRow("speed 0") << QStringList{QStringLiteral("--protocol"), QStringLiteral("text"),
                                                QStringLiteral("--dry-run"), QStringLiteral("--speed"),
                                                QStringLiteral("0")}
                                 << QStringLiteral("--speed 0: must lie in (0, 10]");
        QTest::addRow("loop 0") << QStringList{QStringLiteral("--protocol"), QStringLiteral("text"),
                                               QStringLiteral("--dry-run"), QStringLiteral("--loop"),
                                               QStringLiteral("0")}
                                << QStringLiteral("--loop 0: must lie in [1, 1000000]");
        QTest::addRow("bad baud") << QStringList{QStringLiteral("--protocol"), QStringLiteral("text"),
                                                 QStringLiteral("--dry-run"), QStringLiteral("--baud"),
                                                 QStringLiteral("fast")}
                                  << QStringLiteral("--baud fast: not an integer");
        QTest::addRow("pwm robot on dxl2")
            << QStringList{QStringLiteral("--protocol"), QStringLiteral("dxl2"), QStringLiteral("--dry-run")}
            << QStringLiteral("dxl2 drives dxl_x servos");
    }
    void streamBadInputExitsTwo()
    {
        QFETCH(QStringList, extra);
        QFETCH(QString, message);
        QTemporaryDir dir;
        const QString walk = dir.filePath(QStringLiteral("walk.json"));
        writeWalk(dir, walk);
        QStringList args{QStringLiteral("stream"), QStringLiteral("--gait"), walk};
        if (extra.first() == QLatin1String("--gait="))
            args = {QStringLiteral("stream"),     QStringLiteral("--gait"), dir.filePath(QStringLiteral("none.json")),
                    QStringLiteral("--protocol"), QStringLiteral("text"),   QStringLiteral("--dry-run")};
        else
            args += extra;
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    }

    void streamsToAPseudoTerminal()
    {
        QTemporaryDir dir;
        const QString walk = dir.filePath(QStringLiteral("walk.json"));
        const int n = writeWalk(dir, walk);
        gs::test::Pty pty;
        QVERIFY(pty.ok());
        QProcess p;
        p.start(kCli, {QStringLiteral("stream"), QStringLiteral("--gait"), walk, QStringLiteral("--port"),
                       pty.slavePath(), QStringLiteral("--protocol"), QStringLiteral("text")});
        QByteArray got;
        while (!p.waitForFinished(0) && got.count('\n') < 10000)
            got += pty.read(20);
        got += pty.read(50);
        const QByteArray err = p.readAllStandardError();
        // Exit 0: every frame streamed. A machine that stalls the link thread for a frame period makes it skip a
        // frame: then exit 1 with the count, as the contract says (and nothing held).
        const bool skipped =
            err.contains("0 frames held, ") && err.contains(" skipped") && !err.contains(", 0 skipped\n");
        QVERIFY2(p.exitCode() == 0 || (p.exitCode() == 1 && skipped), err.constData());
        if (p.exitCode() == 0)
            QVERIFY2(err.contains("streamed " + QByteArray::number(n) + " of " + QByteArray::number(n) + " frames"),
                     err.constData());
        // The gait frames' t, in order (0, 0.02, 0.04, ...), never repeated, ending with the last frame.
        const QList<QByteArray> lines = got.trimmed().split('\n');
        int next = 0, seen = 0;
        for (const QByteArray& l : lines) {
            const double t = l.left(l.indexOf(',')).toDouble();
            const long long k = std::llround(t / 0.02);
            if (k >= next && k < n && std::abs(t - k * 0.02) < 1e-4 &&
                l.startsWith(QByteArray::number(k * 0.02, 'f', 4))) {
                next = int(k) + 1;
                ++seen;
            }
        }
        QCOMPARE(next, n);
        QVERIFY(seen >= n - 3);
    }

    void ctrlCIsAnEmergencyStop()
    {
        QTemporaryDir dir;
        const QString walk = dir.filePath(QStringLiteral("walk.json"));
        writeWalk(dir, walk);
        gs::test::Pty pty;
        QProcess p;
        p.start(kCli, {QStringLiteral("stream"), QStringLiteral("--gait"), walk, QStringLiteral("--port"),
                       pty.slavePath(), QStringLiteral("--protocol"), QStringLiteral("ssc32"), QStringLiteral("--loop"),
                       QStringLiteral("1000")});
        QByteArray got;
        while (got.count('\r') < 30)
            got += pty.read(50);
        ::kill(pid_t(p.processId()), SIGINT);
        while (!p.waitForFinished(0))
            got += pty.read(20);
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 1);
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("Ctrl-C: emergency stop") && err.contains("EMERGENCY STOP: last pose held"),
                 err.constData());
        QVERIFY(err.contains("gaitswarm-cli: stopped early or incomplete: emergency stop"));
        // The last thing sent: ESC (the SSC-32 cancels a command the flush may have cut), then the last pose again,
        // as a move without T (it ends at once).
        const QList<QByteArray> moves = got.trimmed().split('\r');
        QVERIFY(!moves.last().contains('T'));
        QVERIFY2(moves.last().startsWith("\x1B#0P"), moves.last().toHex(' ').constData());
    }

    void streamRefusesWhatTheLineCannotCarryAndFlaggedGaitsWithoutForce()
    {
        QTemporaryDir dir;
        const QString walk = dir.filePath(QStringLiteral("walk.json"));
        writeWalk(dir, walk);  // 50 Hz; an SSC-32 frame is 6 x "#cPpppp" + "T20" + CR, about 46 bytes
        gs::test::Pty pty;
        const QStringList streamTo = {QStringLiteral("stream"),     QStringLiteral("--port"), pty.slavePath(),
                                      QStringLiteral("--protocol"), QStringLiteral("ssc32"),  QStringLiteral("--gait")};
        // 46 x 50 = 2300 bytes/s; 9600 baud carries 960 (768 at 80%); 2300 / 0.8 / 0.1 = 28750 baud: 38400 fits.
        Run r = cli(streamTo + QStringList{walk, QStringLiteral("--baud"), QStringLiteral("9600")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("more than 80% of what 9600 baud carries (960 bytes/s)") &&
                     r.err.contains("use 38400 baud or faster"),
                 r.err.constData());
        QVERIFY(pty.read(50).isEmpty());  // refused before the port is opened
        // A flagged gait (the issue's: 0.1 s steps of 0.5 m, 0.2 m lift) needs --force, and says why.
        const QString flagged = dir.filePath(QStringLiteral("flagged.json"));
        cli({QStringLiteral("gait"), QStringLiteral("--robot"), dir.filePath(QStringLiteral("pwm.json")),
             QStringLiteral("--period"), QStringLiteral("0.1"), QStringLiteral("--step-length"), QStringLiteral("0.5"),
             QStringLiteral("--lift-height"), QStringLiteral("0.2"), QStringLiteral("--out"), flagged});
        r = cli(streamTo + QStringList{flagged});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("is flagged") && r.err.contains("not converged") && r.err.contains("--force"),
                 r.err.constData());
        // --force gets past that check (here to the bandwidth one, so that no port opens).
        r = cli(streamTo +
                QStringList{flagged, QStringLiteral("--force"), QStringLiteral("--baud"), QStringLiteral("9600")});
        QCOMPARE(r.code, 2);
        QVERIFY2(!r.err.contains("is flagged") && r.err.contains("baud carries"), r.err.constData());
        QVERIFY(pty.read(50).isEmpty());
        // A dry run says what the stream would do: the same two refusals, no frame printed.
        const QStringList dry = {QStringLiteral("stream"), QStringLiteral("--dry-run"), QStringLiteral("--protocol"),
                                 QStringLiteral("ssc32"), QStringLiteral("--gait")};
        r = cli(dry + QStringList{walk, QStringLiteral("--baud"), QStringLiteral("9600")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("use 38400 baud or faster") && r.out.isEmpty(), r.err.constData());
        r = cli(dry + QStringList{flagged});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("is flagged") && r.out.isEmpty(), r.err.constData());
        r = cli(dry + QStringList{walk, QStringLiteral("--baud"), QStringLiteral("38400")});
        QCOMPARE(r.code, 0);
        QVERIFY(!r.out.isEmpty());
    }

    void portsListsAndExitsZero()
    {
        const Run r = cli({QStringLiteral("ports")});
        QCOMPARE(r.code, 0);
        QVERIFY(!r.out.contains("/dev/pts/"));  // pseudo-terminals are never listed
        QCOMPARE(cli({QStringLiteral("ports"), QStringLiteral("extra")}).code, 2);
    }

    void captureReadsTheServos()
    {
        QTemporaryDir dir;
        const QString robot = dir.filePath(QStringLiteral("pwm.json"));
        QCOMPARE(gs::saveRobotFile(gs::test::pwmRobot(), robot), QString());
        gs::test::Pty pty;
        gs::test::FakeServo fake(pty, gs::LinkProtocol::Maestro);
        // Channel j reports 4 x (1000 + 100 j) quarter-us: servo_deg = (1000 + 100 j - 500) * 180 / 2000.
        for (int j = 0; j < 6; ++j)
            fake.setPosition(j, 4 * (1000 + 100 * j));
        fake.start();
        const Run r =
            cli({QStringLiteral("capture"), QStringLiteral("--port"), pty.slavePath(), QStringLiteral("--protocol"),
                 QStringLiteral("maestro"), QStringLiteral("--robot"), robot, QStringLiteral("--json")});
        fake.stop();
        QVERIFY2(r.code == 0, r.err.constData());
        const QJsonObject o = json(r);
        const QJsonArray angles = o.value(QLatin1String("angles_deg")).toArray();
        QVERIFY2(angles.size() == 6, (r.out + r.err).constData());
        QCOMPARE(o.value(QLatin1String("joints")).toArray().at(0).toString(), QStringLiteral("left_hip"));
        for (int j = 0; j < 6; ++j) {
            const gs::ServoCalibration c = gs::test::pwmRobot().calibration[size_t(j)];
            const double servo = (1000 + 100 * j - 500) * 180.0 / 2000.0;
            const double joint = (servo - c.offsetRad * 180 / M_PI) / c.direction;
            QVERIFY2(std::abs(angles.at(j).toDouble() - joint) < 1e-9, qPrintable(QString::number(j)));
        }
        QCOMPARE(cli({QStringLiteral("capture"), QStringLiteral("--port"), pty.slavePath(),
                      QStringLiteral("--protocol"), QStringLiteral("ssc32")})
                     .code,
                 2);
        // No servo answers: the read times out, exit 1.
        gs::test::Pty silent;
        const Run none =
            cli({QStringLiteral("capture"), QStringLiteral("--port"), silent.slavePath(), QStringLiteral("--protocol"),
                 QStringLiteral("maestro"), QStringLiteral("--robot"), robot});
        QCOMPARE(none.code, 1);
        QVERIFY2(none.err.contains("timeout"), none.err.constData());
    }

    void simulateWalksTheBuiltInGait()
    {
        QTemporaryDir dir;
        const QString gait = dir.filePath(QStringLiteral("walk.json"));
        QCOMPARE(cli({QStringLiteral("gait"), QStringLiteral("--out"), gait}).code, 0);
        const Run r = cli({QStringLiteral("simulate"), QStringLiteral("--gait"), gait});
        QVERIFY2(r.code == 0, r.out.constData());
        for (const char* line :
             {"simulate    GS-6 educational biped: 465 frames", "walk        walked", "feet        left",
              "distance    ", "torso       max pitch", "slip        stance foot per step: max", "servos      joint",
              "            left_ankle", "com         ", "zmp         ", "engine      ",
              "check       distance      met ", "check       no_fall       met ", "result      ok: every check met"})
            QVERIFY2(r.out.contains(line), line);
        QVERIFY(r.err.isEmpty());

        // --json: one object; the walk went where the plan said, every servo within its stall torque.
        const Run j = cli({QStringLiteral("simulate"), QStringLiteral("--gait"), gait, QStringLiteral("--json")});
        QCOMPARE(j.code, 0);
        const QJsonObject o = json(j);
        QCOMPARE(o.value(QLatin1String("ok")).toBool(), true);
        QCOMPARE(o.value(QLatin1String("walked")).toBool(), true);
        QCOMPARE(o.value(QLatin1String("fell")).toBool(), false);
        QVERIFY(o.value(QLatin1String("fall_time_s")).isNull());
        QCOMPARE(o.value(QLatin1String("frames")).toInt(), 465);
        QCOMPARE(o.value(QLatin1String("over_stall_joints")).toArray().size(), 0);
        QCOMPARE(o.value(QLatin1String("settings")).toObject().value(QLatin1String("friction")).toDouble(), 0.8);
        const double planned = o.value(QLatin1String("planned_distance_m")).toDouble();
        QVERIFY(std::abs(planned - 0.12) < 1e-3);
        QVERIFY(std::abs(o.value(QLatin1String("distance_m")).toDouble() - planned) < 0.03 * planned);
        const QJsonArray joints = o.value(QLatin1String("joints")).toArray();
        QCOMPARE(joints.size(), 6);
        QCOMPARE(joints[2].toObject().value(QLatin1String("joint")).toString(), QStringLiteral("left_ankle"));
        for (const QJsonValue& v : joints) {
            const QJsonObject jo = v.toObject();
            QCOMPARE(jo.value(QLatin1String("stall_torque_nm")).toDouble(), 1.5);
            QVERIFY(jo.value(QLatin1String("max_torque_nm")).toDouble() > 0.0);
            QVERIFY(jo.value(QLatin1String("peak_torque_nm")).toDouble() <= 1.5);
        }
        QCOMPARE(o.value(QLatin1String("steps")).toArray().size(), 4);
        QStringList names;
        for (const QJsonValue& v : o.value(QLatin1String("checks")).toArray()) {
            names << v.toObject().value(QLatin1String("name")).toString();
            QVERIFY(v.toObject().value(QLatin1String("met")).toBool());
        }
        QCOMPARE(names, (QStringList{"upright", "distance", "tracking", "stall_torque", "feet_down", "no_fall"}));

        // A limit of the verdict from the command line: more distance than the walk goes fails that check alone.
        const Run far = cli({QStringLiteral("simulate"), QStringLiteral("--gait"), gait,
                             QStringLiteral("--min-distance-share"), QStringLiteral("1.5"), QStringLiteral("--json")});
        QCOMPARE(far.code, 1);
        QCOMPARE(json(far).value(QLatin1String("failed_checks")).toArray(), QJsonArray{QStringLiteral("distance")});
        const Run farText = cli({QStringLiteral("simulate"), QStringLiteral("--gait"), gait,
                                 QStringLiteral("--min-distance-share"), QStringLiteral("1.5")});
        QCOMPARE(farText.code, 1);
        QVERIFY2(farText.out.contains("result      NOT OK: distance failed; went 0.118 m of the planned 0.120 m"),
                 farText.out.constData());
    }

    void simulateWritesIdenticalFilesTwice_data()
    {
        QTest::addColumn<QString>("suffix");
        QTest::addRow("csv") << QStringLiteral("csv");
        QTest::addRow("json") << QStringLiteral("json");
    }
    void simulateWritesIdenticalFilesTwice()
    {
        QFETCH(QString, suffix);
        QTemporaryDir dir;
        const QString gait = dir.filePath(QStringLiteral("walk.json"));
        QCOMPARE(
            cli({QStringLiteral("gait"), QStringLiteral("--steps"), QStringLiteral("2"), QStringLiteral("--out"), gait})
                .code,
            0);
        QByteArray files[2];
        for (int k = 0; k < 2; ++k) {
            const QString out = dir.filePath(QStringLiteral("sim%1.%2").arg(k).arg(suffix));
            const Run r =
                cli({QStringLiteral("simulate"), QStringLiteral("--gait"), gait, QStringLiteral("--out"), out});
            QVERIFY2(r.code == 0, r.out.constData());
            QVERIFY(r.out.contains("written     " + out.toUtf8()));
            QFile f(out);
            QVERIFY(f.open(QIODevice::ReadOnly));
            files[k] = f.readAll();
        }
        QVERIFY(!files[0].isEmpty());
        QCOMPARE(files[0], files[1]);
        if (suffix == QLatin1String("csv")) {
            const QList<QByteArray> rows = files[0].split('\n');
            QCOMPARE(rows.size(), 305 + 2);  // header, 305 frames, the final newline
            QVERIFY(rows[0].startsWith("time_s,phase,stance,left_contact,right_contact,"));
            QCOMPARE(rows[1].split(',').size(), rows[0].split(',').size());
        } else {
            const QJsonObject o = QJsonDocument::fromJson(files[0]).object();
            QCOMPARE(o.value(QLatin1String("format")).toString(), QStringLiteral("gaitswarm-sim"));
            QCOMPARE(o.value(QLatin1String("frames")).toArray().size(), 305);
            QCOMPARE(o.value(QLatin1String("report")).toObject().value(QLatin1String("walked")).toBool(), true);
        }
    }

    /// A robot with 3 kg on its torso, walking the built-in robot's gait: its knees give way and it falls.
    void simulateFallExitsOneAndSaysWhichServo()
    {
        QTemporaryDir dir;
        const QString gait = dir.filePath(QStringLiteral("walk.json"));
        QCOMPARE(cli({QStringLiteral("gait"), QStringLiteral("--out"), gait}).code, 0);
        QJsonObject robot;
        {
            QFile gf(gait);
            QVERIFY(gf.open(QIODevice::ReadOnly));
            robot = QJsonDocument::fromJson(gf.readAll()).object().value(QLatin1String("robot")).toObject();
        }
        robot.insert(QStringLiteral("point_masses"),
                     QJsonArray{QJsonObject{{QStringLiteral("name"), QStringLiteral("sandbag")},
                                            {QStringLiteral("at"), QStringLiteral("torso_top")},
                                            {QStringLiteral("mass"), 3.0}}});
        const QString heavy = dir.filePath(QStringLiteral("heavy.json"));
        QFile hf(heavy);
        QVERIFY(hf.open(QIODevice::WriteOnly));
        hf.write(QJsonDocument(robot).toJson());
        hf.close();
        const Run r =
            cli({QStringLiteral("simulate"), QStringLiteral("--gait"), gait, QStringLiteral("--robot"), heavy});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.out.contains("walk        FELL "), r.out.constData());
        QVERIFY2(r.out.contains("result      NOT OK: ") && r.out.contains("no_fall") && r.out.contains("stall_torque"),
                 r.out.constData());
        const Run j = cli({QStringLiteral("simulate"), QStringLiteral("--gait"), gait, QStringLiteral("--robot"), heavy,
                           QStringLiteral("--json")});
        QCOMPARE(j.code, 1);
        const QJsonObject o = json(j);
        QCOMPARE(o.value(QLatin1String("fell")).toBool(), true);
        QVERIFY(o.value(QLatin1String("fall_time_s")).toDouble() < 2.0);
        QVERIFY(o.value(QLatin1String("over_stall_joints")).toArray().contains(QStringLiteral("right_knee")));
    }

    void simulateBadInputExitsTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString s = QStringLiteral("simulate");
        const QString missing = QStringLiteral("/no/such/walk.json");
        QTest::addRow("no gait") << QStringList{s} << "--gait FILE.json is required";
        QTest::addRow("gait missing") << QStringList{s, QStringLiteral("--gait"), missing}
                                      << "/no/such/walk.json: cannot read";
        QTest::addRow("gait not a gait") << QStringList{s, QStringLiteral("--gait"), kArm}
                                         << "unknown field (expected one of: format, version, robot";
        QTest::addRow("bad suffix") << QStringList{s, QStringLiteral("--gait"), missing, QStringLiteral("--out"),
                                                   QStringLiteral("/tmp/x.txt")}
                                    << "--out /tmp/x.txt: the file must end in .csv or .json";
        QTest::addRow("friction not a number")
            << QStringList{s, QStringLiteral("--gait"), missing, QStringLiteral("--friction"), QStringLiteral("grippy")}
            << "--friction grippy: not a finite number";
        QTest::addRow("stray word") << QStringList{s, QStringLiteral("walk.json")}
                                    << "unexpected argument \"walk.json\"";
        QTest::addRow("unknown option") << QStringList{s, QStringLiteral("--gaits"), missing}
                                        << "Unknown option 'gaits'";
    }
    void simulateBadInputExitsTwo() { badInputExitsTwo(); }

    /// Bad values found once the gait is read: still exit 2, nothing written.
    void simulateBadValuesExitTwo()
    {
        QTemporaryDir dir;
        const QString gait = dir.filePath(QStringLiteral("walk.json"));
        QCOMPARE(
            cli({QStringLiteral("gait"), QStringLiteral("--steps"), QStringLiteral("1"), QStringLiteral("--out"), gait})
                .code,
            0);
        const QString out = dir.filePath(QStringLiteral("sim.csv"));
        const struct {
            QStringList args;
            const char* message;
        } cases[] = {
            {{QStringLiteral("--friction"), QStringLiteral("-1")},
             "--friction: sim.friction = -1: must lie in [0, 10]"},
            {{QStringLiteral("--robot"), kArm}, "arm.json: type = \"chain\": the simulation needs a biped"},
            {{QStringLiteral("--torque-share"), QStringLiteral("2")},
             "sim.verdict.torque_share = 2: must lie in (0, 1]"},
            {{QStringLiteral("--upright-deg"), QStringLiteral("x")}, "--upright-deg"},
            {{QStringLiteral("--out"), QStringLiteral("/no/such/dir/sim.csv")}, "/no/such/dir/sim.csv: cannot write"},
        };
        for (const auto& c : cases) {
            QStringList args{QStringLiteral("simulate"), QStringLiteral("--gait"), gait};
            args << c.args;
            if (!args.contains(QStringLiteral("--out")))
                args << QStringLiteral("--out") << out;
            const Run r = cli(args);
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains(c.message), r.err.constData());
            QVERIFY(r.out.isEmpty());
            QVERIFY(!QFile::exists(out));
        }
        const Run help = cli({QStringLiteral("simulate"), QStringLiteral("--help")});
        QCOMPARE(help.code, 0);
        for (const char* option :
             {"--gait", "--robot", "--friction", "--out", "--json", "Exit codes", "--min-distance-share",
              "--tracking-deg", "--torque-share", "--feet-off-s", "--upright-deg"})
            QVERIFY2(help.out.contains(option), option);
        QVERIFY(cli({QStringLiteral("--help")}).out.contains("simulate"));
    }

private:
    /// A 1-step walk at 50 Hz on the pwm robot, written by the CLI; returns its frame count.
    static int writeWalk(const QTemporaryDir& dir, const QString& walk)
    {
        const QString robot = dir.filePath(QStringLiteral("pwm.json"));
        gs::saveRobotFile(gs::test::pwmRobot(), robot);
        cli({QStringLiteral("gait"), QStringLiteral("--robot"), robot, QStringLiteral("--steps"), QStringLiteral("1"),
             QStringLiteral("--rate"), QStringLiteral("50"), QStringLiteral("--out"), walk});
        const gs::GaitLoad g = gs::loadGaitJson(walk);
        return g.gait ? int(g.gait->frames.size()) : -1;
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
