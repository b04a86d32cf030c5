// Robot files: the documented forms parse, real files round-trip, every bad value is rejected with the file,
// the JSON path, the value and the reason.

#include "io/gaitfile.h"
#include "io/robotfile.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/chainmodel.h"
#include "kinematics/jointtable.h"
#include "kinematics/modelfactory.h"
#include "kinematics/robotvalidation.h"
#include "link/servomap.h"
#include "link/servotable.h"
#include "sim/servomodel.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <numbers>

using namespace gs;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
const QString kArm = QStringLiteral(GAITSWARM_TEST_DATA "/arm.json");

QByteArray armWith(const QString& from, const QString& to)
{
    QFile f(kArm);
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(kArm));
    QByteArray text = f.readAll();
    if (!text.contains(from.toUtf8()))
        qFatal("test data has no %s", qPrintable(from));
    return text.replace(from.toUtf8(), to.toUtf8());
}
}  // namespace

class TestRobotFile : public QObject {
    Q_OBJECT
private Q_SLOTS:
    // One joint table (kinematics/jointtable.h): the model, the servo table, the simulator's servos and the gait
    // file's columns all take the robot's joints in the same order.
    void everyPartTakesTheJointsInOneOrder()
    {
        const RobotDescription biped = defaultRobot();
        const QStringList names = jointNames(biped);
        QCOMPARE(names, (QStringList{QStringLiteral("left_hip"), QStringLiteral("left_knee"),
                                     QStringLiteral("left_ankle"), QStringLiteral("right_hip"),
                                     QStringLiteral("right_knee"), QStringLiteral("right_ankle")}));
        const auto model = makeModel(biped);
        QCOMPARE(qsizetype(model->joints().size()), names.size());
        for (qsizetype j = 0; j < names.size(); ++j) {
            QCOMPARE(model->joints()[size_t(j)].name, names[j]);
            QCOMPARE(bipedJointIndex(names[j]), int(j));
        }
        const ServoTableBuild table = ServoTable::build(biped, LinkProtocol::Dxl1);
        QVERIFY2(table.table, qPrintable(table.error));
        QCOMPARE(table.table->jointNames(), names);
        const std::vector<ServoSpec> servos = servoSpecs(biped, ServoSettings{});
        QCOMPARE(qsizetype(servos.size()), names.size());
        for (qsizetype j = 0; j < names.size(); ++j)
            QCOMPARE(servos[size_t(j)].joint, names[j]);
        QStringList columns;
        for (const QString& c : gaitCsvColumns())
            if (c.endsWith(QLatin1String("_deg")) && c != QLatin1String("torso_pitch_deg"))
                columns << c.chopped(4);
        QCOMPARE(columns.mid(0, names.size()), names);
        QCOMPARE(bipedJointIndex(QStringLiteral("left_elbow")), -1);

        RobotDescription chain;
        chain.type = RobotType::Chain;
        chain.chain.links = {{0.1, 0.1, 0.05, {QStringLiteral("shoulder"), -1.0, 1.0}},
                             {0.1, 0.1, 0.05, {QStringLiteral("elbow"), -1.0, 1.0}}};
        QCOMPARE(jointNames(chain), (QStringList{QStringLiteral("shoulder"), QStringLiteral("elbow")}));
        QCOMPARE(makeModel(chain)->joints()[1].name, QStringLiteral("elbow"));
    }

    void readsTheDocumentedChain()
    {
        const RobotLoad l = loadRobotFile(kArm);
        QVERIFY2(l.robot, qPrintable(l.error));
        QCOMPARE(l.robot->name, QStringLiteral("arm"));
        QCOMPARE(l.robot->type, RobotType::Chain);
        const auto& links = l.robot->chain.links;
        QCOMPARE(links.size(), size_t(2));
        QCOMPARE(links[1].joint.name, QStringLiteral("elbow"));
        QCOMPARE(links[1].joint.minRad, -150 * kDeg);
        QCOMPARE(links[0].comOffset, 0.15);  // documented default: mid-link
        const auto model = makeModel(*l.robot);
        const auto pose = model->pose(Eigen::Vector2d(0, 90 * kDeg));
        QVERIFY((pose.point(*model, QStringLiteral("tip")) - Eigen::Vector2d(0.3, 0.2)).norm() < 1e-15);
    }

    void defaultRobotIsCompiledIn()
    {
        const RobotLoad l = loadRobotFile(QString::fromLatin1(kDefaultRobotResource));
        QVERIFY2(l.robot, qPrintable(l.error));
        QCOMPARE(l.robot->type, RobotType::Biped);
        QCOMPARE(l.robot->calibration.size(), size_t(6));
        const auto model = makeModel(*l.robot);
        QCOMPARE(model->dof(), 6);
        QCOMPARE(model->joints()[1].name, QStringLiteral("left_knee"));
        QVERIFY(model->totalMass() > 0.5 && model->totalMass() < 1.5);
    }

    void roundTripsRealFiles()
    {
        QTemporaryDir dir;
        for (const QString& source : {kArm, QString::fromLatin1(kDefaultRobotResource)}) {
            const RobotDescription original = *loadRobotFile(source).robot;
            const QString path = dir.filePath(QStringLiteral("robot.json"));
            QCOMPARE(saveRobotFile(original, path), QString());
            const RobotLoad back = loadRobotFile(path);
            QVERIFY2(back.robot, qPrintable(back.error));
            QCOMPARE(robotToJson(*back.robot), robotToJson(original));
            // Same kinematics, to the last bit of what degrees can carry.
            const auto a = makeModel(original), b = makeModel(*back.robot);
            QVERIFY((a->lowerLimits() - b->lowerLimits()).cwiseAbs().maxCoeff() < 1e-15);
            const Eigen::VectorXd q = Eigen::VectorXd::Constant(a->dof(), 0.1);
            QCOMPARE(a->pose(q).com(), b->pose(q).com());
        }
    }

    void failedWriteLeavesNothingBehind()
    {
        QTemporaryDir dir;
        const RobotDescription robot = *loadRobotFile(kArm).robot;
        const QString missingDir = dir.filePath(QStringLiteral("no/such/dir/robot.json"));
        const QString error = saveRobotFile(robot, missingDir);
        QVERIFY2(error.startsWith(missingDir + QStringLiteral(": cannot write")), qPrintable(error));
        QVERIFY(!QFile::exists(missingDir));
        // A good write leaves exactly the file: no temporary beside it.
        QCOMPARE(saveRobotFile(robot, dir.filePath(QStringLiteral("a.json"))), QString());
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("a.json")});
    }

    void rejectsBadInput_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");  // the path, value and reason, as the message shows them
        auto row = [](const char* name, const QByteArray& json, const char* expected) {
            QTest::addRow("%s", name) << json << QString::fromUtf8(expected);
        };
        const QString len = QStringLiteral("\"length\":0.3,");
        row("missing length", armWith(len, QString()), "links[0].length = (missing): required field is missing");
        row("length not a number", armWith(len, QStringLiteral("\"length\":\"long\",")),
            "links[0].length = \"long\": must be a number");
        row("length infinite", armWith(len, QStringLiteral("\"length\":1e999,")),
            "line 1, column 106: invalid JSON: illegal number");
        row("length zero", armWith(len, QStringLiteral("\"length\":0,")),
            "links[0].length = 0: must lie in [0.002, 10] m");
        row("length negative", armWith(len, QStringLiteral("\"length\":-0.3,")),
            "links[0].length = -0.3: must lie in [0.002, 10] m");
        row("com beyond the link", armWith(len, QStringLiteral("\"length\":0.3,\"com\":0.46,")),
            "links[0].com = 0.46: must lie within the link's length plus half of it beyond either end: [-0.15, 0.45] "
            "m");
        row("negative mass",
            armWith(QStringLiteral("\"mass\":0.1,\"joint\":{\"name\":\"elbow\""),
                    QStringLiteral("\"mass\":-1,\"joint\":{\"name\":\"elbow\"")),
            "links[1].mass = -1: must be >= 0");
        row("min above max", armWith(QStringLiteral("\"min_deg\":-150"), QStringLiteral("\"min_deg\":170")),
            "links[1].joint.min_deg = 170: must be <= max_deg (150)");
        row("null limit", armWith(QStringLiteral("\"max_deg\":150"), QStringLiteral("\"max_deg\":null")),
            "links[1].joint.max_deg = null: must be a number");
        row("unknown type", armWith(QStringLiteral("\"type\":\"chain\""), QStringLiteral("\"type\":\"hexapod\"")),
            "type = \"hexapod\": unknown robot type");
        row("unknown version", armWith(QStringLiteral("\"version\":1"), QStringLiteral("\"version\":2")),
            "version = 2: unsupported version");
        row("wrong format", armWith(QStringLiteral("gaitswarm-robot"), QStringLiteral("urdf")), "format = \"urdf\"");
        row("unknown field",
            armWith(QStringLiteral("\"mass\":0.1,\"joint\":{\"name\":\"shoulder\""),
                    QStringLiteral("\"mas\":0.1,\"joint\":{\"name\":\"shoulder\"")),
            "links[0].mas = 0.1: unknown field");
        row("duplicate joint", armWith(QStringLiteral("\"elbow\""), QStringLiteral("\"shoulder\"")),
            "links[1].joint.name = \"shoulder\": joint names must be unique");
        row("no links",
            QByteArray(R"({"format":"gaitswarm-robot","version":1,"name":"arm","type":"chain","links":[]})"),
            "links = [array of 0]: a chain needs at least one link");
        row("NaN as text", armWith(len, QStringLiteral("\"length\":\"NaN\",")),
            "links[0].length = \"NaN\": must be a number");
        row("base not a pair", armWith(QStringLiteral("\"base\":[0,0]"), QStringLiteral("\"base\":[0]")),
            "base = [array of 1]: must be [x, y]");
        row("absurd length", armWith(len, QStringLiteral("\"length\":1e300,")),
            "links[0].length = 1e+300: must lie in [0.002, 10] m");
        row("absurd mass",
            armWith(QStringLiteral("\"mass\":0.1,\"joint\":{\"name\":\"elbow\""),
                    QStringLiteral("\"mass\":1e300,\"joint\":{\"name\":\"elbow\"")),
            "links[1].mass = 1e+300: must lie in [0, 1000] kg");
        row("long value cut short",
            armWith(QStringLiteral("\"name\":\"arm\","),
                    QStringLiteral("\"name\":\"arm\",\"note\":\"") + QString(300, u'x') + QStringLiteral("\",")),
            "(300 characters): unknown field");
        row("syntax error", armWith(QStringLiteral("\"name\":\"arm\","), QStringLiteral("\"name\":\"arm\",,")),
            "line 1, column");
        row("not an object", QByteArray("[1, 2]"), "must be a JSON object");
        row("empty file", QByteArray(""), "invalid JSON");
    }
    void rejectsBadInput()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const RobotLoad l = parseRobot(json, QStringLiteral("bad-robot.json"));
        QVERIFY(!l.robot);
        QVERIFY2(l.error.startsWith(QLatin1String("bad-robot.json: ")), qPrintable(l.error));
        QVERIFY2(l.error.contains(expected), qPrintable(l.error));
    }

    void rejectsBadBipedAndCalibration_data()
    {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("expected");
        QTest::addRow("knee limits inverted") << "\"knee\":  { \"min_deg\": -130, \"max_deg\": 0 }"
                                              << "\"knee\":  { \"min_deg\": 10, \"max_deg\": 0 }"
                                              << "joints.knee.min_deg = 10: must be <= max_deg (0)";
        QTest::addRow("no ankle height") << "\"ankle_height\": 0.033,"
                                         << ""
                                         << "foot.ankle_height = (missing)";
        QTest::addRow("calibrated unknown joint") << "\"joint\": \"left_hip\""
                                                  << "\"joint\": \"left_elbow\""
                                                  << "calibration[0].joint = \"left_elbow\": no joint of that name";
        QTest::addRow("direction 2") << "\"servo_id\": 1, \"offset_deg\": 150, \"direction\": 1"
                                     << "\"servo_id\": 1, \"offset_deg\": 150, \"direction\": 2"
                                     << "calibration[0].direction = 2: must be 1 or -1";
        QTest::addRow("servo id twice") << "\"servo_id\": 2,"
                                        << "\"servo_id\": 1,"
                                        << "calibration[1].servo_id = 1: already used by joint left_hip";
        QTest::addRow("calibrated range narrower than the limits")
            << "\"joint\": \"left_knee\",   \"servo_id\": 2, \"offset_deg\": 150, \"direction\": 1, \"min_deg\": -130"
            << "\"joint\": \"left_knee\",   \"servo_id\": 2, \"offset_deg\": 150, \"direction\": 1, \"min_deg\": -100"
            << "calibration[1].min_deg = -100: the calibrated range [-100, 0] deg must contain the joint limits [-130, "
               "0] deg of left_knee";
        QTest::addRow("fractional servo id") << "\"servo_id\": 2,"
                                             << "\"servo_id\": 2.5,"
                                             << "calibration[1].servo_id = 2.5: must be an integer";
    }
    void rejectsBadBipedAndCalibration()
    {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, expected);
        QFile f(QString::fromLatin1(kDefaultRobotResource));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        QVERIFY2(text.contains(from.toUtf8()), qPrintable(from));
        text.replace(from.toUtf8(), to.toUtf8());
        const RobotLoad l = parseRobot(text, QStringLiteral("biped.json"));
        QVERIFY(!l.robot);
        QVERIFY2(l.error.contains(expected), qPrintable(l.error));
    }

    void calibrationMapsAndGuardsServoCommands()
    {
        RobotDescription robot = defaultRobot();
        robot.calibration[3].offsetRad = 10 * kDeg;  // right_hip: mirrored servo with a 10 degree horn offset
        const auto model = makeModel(robot);
        Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
        q[BipedModel::RightHip] = 30 * kDeg;
        q[BipedModel::LeftKnee] = -45 * kDeg;
        const ServoCommands ok = servoCommands(robot, *model, q);
        QVERIFY2(ok.error.isEmpty(), qPrintable(ok.error));
        QCOMPARE(ok.commands.size(), size_t(6));
        QCOMPARE(ok.commands[1].servoId, 2);
        QVERIFY(std::abs(ok.commands[1].servoDeg - (150.0 - 45.0)) < 1e-12);  // AX-12 centred at 150 degrees
        QCOMPARE(ok.commands[3].servoId, 4);
        QVERIFY(std::abs(ok.commands[3].servoDeg - (10.0 - 30.0)) < 1e-12);  // offset + direction * angle
        // One joint past its calibrated range: the whole command is refused.
        q[BipedModel::LeftKnee] = 5 * kDeg;
        const ServoCommands refused = servoCommands(robot, *model, q);
        QVERIFY(refused.commands.empty());
        QVERIFY2(refused.error.contains(
                     QLatin1String("left_knee at 5.000 deg is outside its calibrated range [-130, 0] deg")),
                 qPrintable(refused.error));
        robot.calibration.clear();
        QVERIFY(servoCommands(robot, *model, Eigen::VectorXd::Zero(6)).error.contains(QLatin1String("no calibration")));
    }

    void validateReportsEveryProblemAsData()
    {
        QVERIFY(validate(defaultRobot()).empty());
        RobotDescription r = defaultRobot();  // edited in memory, as the designer's robot panel does
        r.biped.thigh.length = -0.1;
        r.biped.knee.minRad = 10 * kDeg;  // above its max (0)
        r.calibration[2].servoId = 300;
        r.calibration[4].direction = 3;
        const FieldErrors e = validate(r);
        QCOMPARE(e.size(), size_t(4));
        QCOMPARE(e[0], (FieldError{"thigh.length", "-0.1", "must lie in [0.002, 10] m"}));
        QCOMPARE(e[1], (FieldError{"joints.knee.min_deg", "10", "must be <= max_deg (0)"}));
        QCOMPARE(e[2], (FieldError{"calibration[2].servo_id", "300", "must lie in [0, 253]"}));
        QCOMPARE(e[3], (FieldError{"calibration[4].direction", "3", "must be 1 or -1"}));
        // The reader reports the same problems, with the file and every line.
        const RobotLoad l = parseRobot(QJsonDocument(robotToJson(r)).toJson(), QStringLiteral("edited.json"));
        QVERIFY(!l.robot);
        QCOMPARE(l.errors, e);
        QCOMPARE(l.error.count(u'\n'), 3);
        QVERIFY(l.error.startsWith(QLatin1String("edited.json: thigh.length = -0.1: must lie in [0.002, 10] m\n")));
    }

    void servoFamiliesAndTheirRanges_data()
    {
        QTest::addColumn<int>("family");
        QTest::addColumn<double>("offsetDeg");
        QTest::addColumn<QString>("expected");  // empty: valid
        // The default robot's left knee: joint [-130, 0] deg, direction 1.
        QTest::addRow("AX-12 centred") << int(ServoFamily::DxlAx) << 150.0 << QString();
        QTest::addRow("AX-12 offset 0: negative positions")
            << int(ServoFamily::DxlAx) << 0.0 << "maps the calibrated range to servo [-130, 0] deg";
        QTest::addRow("AX-12 past 300") << int(ServoFamily::DxlAx) << 320.0 << "outside what a dxl_ax servo takes";
        QTest::addRow("X series at 359") << int(ServoFamily::DxlX) << 359.0 << QString();
        QTest::addRow("X series below 0")
            << int(ServoFamily::DxlX) << -1.0 << "outside what a dxl_x servo takes ([0, 360] deg)";
        QTest::addRow("hobby servo at 135") << int(ServoFamily::Pwm) << 135.0 << QString();
        QTest::addRow("hobby servo at 90") << int(ServoFamily::Pwm) << 90.0 << "outside what a pwm servo takes";
    }
    void servoFamiliesAndTheirRanges()
    {
        QFETCH(int, family);
        QFETCH(double, offsetDeg);
        QFETCH(QString, expected);
        RobotDescription r = defaultRobot();
        ServoCalibration& knee = r.calibration[1];
        knee.family = ServoFamily(family);
        knee.offsetRad = offsetDeg * kDeg;
        const FieldErrors e = validate(r);
        if (expected.isEmpty()) {
            QVERIFY2(e.empty(), qPrintable(formatErrors(e)));
            // What validates round-trips through the file, every new field included.
            knee.pulseAt0Us = 600;
            knee.pulseAt180Us = 2400;
            knee.maxSpeed = 200 * kDeg;
            knee.stallTorque = 0.8;
            const RobotLoad l = parseRobot(QJsonDocument(robotToJson(r)).toJson(), QStringLiteral("r.json"));
            QVERIFY2(l.robot, qPrintable(l.error));
            QCOMPARE(l.robot->calibration[1].family, knee.family);
            QCOMPARE(l.robot->calibration[1].pulseAt0Us, 600.0);
            QCOMPARE(l.robot->calibration[1].stallTorque, 0.8);
            QVERIFY(std::abs(l.robot->calibration[1].maxSpeed - 200 * kDeg) < 1e-12);
        } else {
            QCOMPARE(e.size(), size_t(1));
            QCOMPARE(e[0].path, QStringLiteral("calibration[1].offset_deg"));
            QVERIFY2(e[0].reason.contains(expected), qPrintable(e[0].reason));
        }
    }

    void servoFieldsInTheFile()
    {
        QFile f(QString::fromLatin1(kDefaultRobotResource));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        const RobotLoad ok = parseRobot(text, QStringLiteral("b.json"));
        QVERIFY(ok.robot);
        QCOMPARE(ok.robot->calibration[0].family, ServoFamily::DxlAx);  // from the top-level "servo"
        QVERIFY(std::abs(ok.robot->calibration[0].maxSpeed - 354 * kDeg) < 1e-12);
        QByteArray bad = text;
        bad.replace("\"servo\": \"dxl_ax\"", "\"servo\": \"stepper\"");
        const RobotLoad l = parseRobot(bad, QStringLiteral("b.json"));
        QVERIFY(!l.robot);
        QVERIFY2(l.error.contains(QLatin1String("b.json: servo = \"stepper\": expected one of: pwm, dxl_ax, dxl_x")),
                 qPrintable(l.error));
        QByteArray pwm = text;
        pwm.replace("\"servo\": \"dxl_ax\"", "\"servo\": \"pwm\"");
        pwm.replace("\"servo_id\": 1, \"offset_deg\": 150,",
                    "\"servo_id\": 1, \"offset_deg\": 90, \"pulse_180_us\": 500,");
        const RobotLoad p = parseRobot(pwm, QStringLiteral("b.json"));
        QVERIFY(!p.robot);
        QVERIFY2(p.error.contains(QLatin1String("calibration[0].pulse_180_us = 500: must differ from pulse_0_us")),
                 qPrintable(p.error));
    }

    void missingFileIsNamed()
    {
        const RobotLoad l = loadRobotFile(QStringLiteral("/no/such/robot.json"));
        QVERIFY(!l.robot);
        QVERIFY2(l.error.startsWith(QLatin1String("/no/such/robot.json: cannot read")), qPrintable(l.error));
    }
};

QTEST_GUILESS_MAIN(TestRobotFile)
#include "tst_robotfile.moc"
