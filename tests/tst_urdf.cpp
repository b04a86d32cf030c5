// URDF import (core/urdf): the numbers of robots written for this suite computed by hand, the imported robot's
// forward kinematics against the URDF's own (composed here from urdfdom's joint origins and axes), mesh bounds,
// and every refusal with its message.

#include "gait/gaitgenerator.h"
#include "gait/gaitparameters.h"
#include "io/robotfile.h"
#include "kinematics/modelfactory.h"
#include "urdf/meshbounds.h"
#include "urdf/urdfimport.h"
#include "urdf/urdfreader.h"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>
#include <map>
#include <random>

using namespace gs;

namespace {

const QString kDir = QStringLiteral(GAITSWARM_TEST_DATA "/urdf/");
constexpr double kHalfTurn = 3.14159265358979323846;

/// planar6.urdf (or `source`) with the first `count` occurrences of `from` replaced by `to`, written to `path`.
bool writePlanar6With(const QString& from, const QString& to, const QString& path, int count,
                      const QString& source = kDir + "planar6.urdf")
{
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly))
        return false;
    QString text = QString::fromUtf8(in.readAll());
    in.close();
    for (int k = 0; k < count; ++k) {
        const qsizetype at = text.indexOf(from);
        if (at < 0)
            return false;
        text.replace(at, from.size(), to);
    }
    QFile out(path);
    return out.open(QIODevice::WriteOnly) && out.write(text.toUtf8()) == text.toUtf8().size();
}

UrdfImport imported(const QString& file, const UrdfImportOptions& o = {})
{
    UrdfImport r = importUrdf(kDir + file, o);
    if (!r.robot)
        qWarning("%s", qPrintable(r.refusal));
    return r;
}

/// How the test reads a URDF robot: the sagittal axes and, per GaitSwarm joint, the URDF joint, the sign and the
/// zero offset, all written down by hand from the file.
struct HandFrame {
    Eigen::Vector3d forward, up;
    QStringList joints;     // robot order
    std::vector<int> sign;  // GaitSwarm angle = sign * URDF angle + zero
    std::vector<double> zero;
    Eigen::Vector3d sole[2], toe[2];  // in each foot link's frame
    QString foot[2];
};

HandFrame planarFrame()
{
    HandFrame h;
    h.forward = {1, 0, 0};
    h.up = {0, 0, 1};
    h.joints = {"l_hip", "l_knee", "l_ankle", "r_hip", "r_knee", "r_ankle"};
    h.sign = {-1, -1, -1, -1, -1, -1};  // every axis +y, the robot's left: positive turns extend the hip
    h.zero = {0, 0, 0, 0, 0, 0};
    for (int s = 0; s < 2; ++s) {
        h.sole[s] = {0, 0, -0.04};
        h.toe[s] = {0.08, 0, -0.04};
    }
    h.foot[0] = "l_foot";
    h.foot[1] = "r_foot";
    return h;
}

/// biped12.urdf: the knee 0.01 ahead of the hip-ankle line gives the zero offsets.
HandFrame biped12Frame()
{
    HandFrame h;
    h.forward = {std::cos(kHalfTurn / 6), 0, -std::sin(kHalfTurn / 6)};
    h.up = {0, 1, 0};
    h.joints = {"l_hip_pitch", "l_knee", "l_ankle_pitch", "r_hip_pitch", "r_knee", "r_ankle_pitch"};
    h.sign = {-1, 1, -1, 1, -1, 1};
    const double zh = std::atan(0.1), zk = -std::atan(0.1) - std::atan(1.0 / 12), za = std::atan(1.0 / 12);
    h.zero = {zh, zk, za, zh, zk, za};
    h.sole[0] = {0, 0, -0.0475};  // the left foot's frame is turned: x left, y back
    h.toe[0] = {0, -0.095, -0.0475};
    h.sole[1] = {0, 0, -0.0475};
    h.toe[1] = {0.095, 0, -0.0475};
    h.foot[0] = "l_foot";
    h.foot[1] = "r_foot";
    return h;
}

/// The URDF's own forward kinematics: every link's frame from urdfdom's joint origins and axes at `q`.
std::map<std::string, Eigen::Isometry3d> urdfFk(const urdf::ModelInterface& m, const std::map<std::string, double>& q)
{
    std::map<std::string, Eigen::Isometry3d> frames;
    std::vector<urdf::LinkConstSharedPtr> todo = {m.getRoot()};
    frames[m.getRoot()->name] = Eigen::Isometry3d::Identity();
    while (!todo.empty()) {
        const urdf::LinkConstSharedPtr link = todo.back();
        todo.pop_back();
        for (const urdf::JointSharedPtr& j : link->child_joints) {
            const urdf::Pose& o = j->parent_to_joint_origin_transform;
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.translate(Eigen::Vector3d(o.position.x, o.position.y, o.position.z));
            t.rotate(Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z));
            const auto at = q.find(j->name);
            if (at != q.end())
                t.rotate(Eigen::AngleAxisd(at->second, Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z)));
            frames[j->child_link_name] = frames[link->name] * t;
            todo.push_back(m.getLink(j->child_link_name));
        }
    }
    return frames;
}

Eigen::Vector2d onPlane(const HandFrame& h, const Eigen::Vector3d& p, const Eigen::Vector3d& hip)
{
    return {(p - hip).dot(h.forward), (p - hip).dot(h.up)};
}

QByteArray binaryStl(const std::vector<Eigen::Vector3f>& vertices)
{
    QByteArray data(80, 'x');  // a header that starts like an ASCII file would
    data.replace(0, 5, "solid");
    const quint32 n = quint32(vertices.size() / 3);
    data.append(reinterpret_cast<const char*>(&n), 4);
    for (quint32 t = 0; t < n; ++t) {
        data.append(QByteArray(12, '\0'));
        for (int v = 0; v < 3; ++v)
            data.append(reinterpret_cast<const char*>(vertices[3 * t + v].data()), 12);
        data.append(QByteArray(2, '\0'));
    }
    return data;
}

}  // namespace

class TestUrdf : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void planarBipedNumbers();
    void biped12Numbers();
    void forwardKinematicsMatchesTheUrdf_data();
    void forwardKinematicsMatchesTheUrdf();
    void meshFeet();
    void meshBoxes();
    void meshPaths();
    void refusals_data();
    void refusals();
    void hostileNumbersAreRefused_data();
    void hostileNumbersAreRefused();
    void servoLimitsAreMovedIntoTheRobotFileRange();
    void rangesPastATurnAreNarrowed();
    void mapOverridesTheDetection();
    void legChoice();
    void sideOfNames_data();
    void sideOfNames();
    void roundTripsAndWalks_data();
    void roundTripsAndWalks();
};

void TestUrdf::planarBipedNumbers()
{
    const UrdfImport r = imported("planar6.urdf");
    QVERIFY(r.robot);
    const BipedDescription& b = r.robot->biped;
    QCOMPARE(r.robot->name, QStringLiteral("planar6"));
    QCOMPARE(r.robot->type, RobotType::Biped);
    // Lengths: hips at z = 0, knees 0.10 below, ankles 0.12 further; the foot box spans x [-0.04, 0.08] and
    // z [-0.04, -0.02] under its ankle.
    QVERIFY(std::abs(b.thigh.length - 0.10) < 1e-12);
    QVERIFY(std::abs(b.shank.length - 0.12) < 1e-12);
    QVERIFY(std::abs(b.foot.ankleHeight - 0.04) < 1e-12);
    QVERIFY(std::abs(b.foot.heel - 0.04) < 1e-12);
    QVERIFY(std::abs(b.foot.toe - 0.08) < 1e-12);
    QVERIFY(std::abs(b.torso.length - 0.10) < 1e-12);  // the pelvis box's top
    // Masses and centres: the pelvis COM (0.01, 0.05) keeps 0.05 along the torso, drops 0.01.
    QVERIFY(std::abs(b.torso.mass - 1.0) < 1e-12 && std::abs(b.torso.comOffset - 0.05) < 1e-12);
    QVERIFY(std::abs(b.thigh.mass - 0.2) < 1e-12 && std::abs(b.thigh.comOffset - 0.04) < 1e-12);
    QVERIFY(std::abs(b.shank.mass - 0.15) < 1e-12 && std::abs(b.shank.comOffset - 0.05) < 1e-12);
    QVERIFY(std::abs(b.foot.mass - 0.1) < 1e-12);
    QVERIFY((b.foot.com - Eigen::Vector2d(0.01, 0.02)).norm() < 1e-12);
    QVERIFY(std::abs(r.projection.droppedComOffset - 0.01) < 1e-12);
    QVERIFY(std::abs(b.torso.mass + 2 * (b.thigh.mass + b.shank.mass + b.foot.mass) - 1.9) < 1e-12);
    // Limits: every axis is +y (left), so GaitSwarm's angle is minus the URDF's: hip [-1.5, 1] -> [-1, 1.5].
    QVERIFY(std::abs(b.hip.minRad + 1.0) < 1e-12 && std::abs(b.hip.maxRad - 1.5) < 1e-12);
    QVERIFY(std::abs(b.knee.minRad + 2.2) < 1e-12 && std::abs(b.knee.maxRad) < 1e-12);
    QVERIFY(std::abs(b.ankle.minRad + 0.8) < 1e-12 && std::abs(b.ankle.maxRad - 0.9) < 1e-12);
    // Calibration: ids 1-6, the URDF's direction, the servo's centre at the URDF's zero, velocity and effort.
    QCOMPARE(int(r.robot->calibration.size()), 6);
    const ServoCalibration& hip = r.robot->calibration[0];
    QCOMPARE(hip.joint, QStringLiteral("left_hip"));
    QCOMPARE(hip.servoId, 1);
    QCOMPARE(hip.direction, -1);
    QCOMPARE(hip.family, ServoFamily::DxlX);
    QVERIFY(std::abs(hip.offsetRad - kHalfTurn) < 1e-12);
    QCOMPARE(hip.maxSpeed, 5.0);
    QCOMPARE(hip.stallTorque, 2.5);
    QCOMPARE(r.robot->calibration[5].joint, QStringLiteral("right_ankle"));
    QCOMPARE(r.robot->calibration[5].maxSpeed, 6.0);
    QCOMPARE(r.robot->calibration[5].stallTorque, 1.5);
    QCOMPARE(r.projection.joints[0].urdfJoint, QStringLiteral("l_hip"));
    QCOMPARE(r.projection.joints[4].urdfJoint, QStringLiteral("r_knee"));
    QVERIFY(r.frozen.isEmpty());
    QVERIFY2(r.warnings.isEmpty(), qPrintable(r.warnings.join('\n')));
    QVERIFY(r.robot->source.contains(QStringLiteral("planar6.urdf")));
    QVERIFY(r.legs->sidesFrom.contains(QStringLiteral("forward")));
}

void TestUrdf::biped12Numbers()
{
    const UrdfImport r = imported("biped12.urdf");
    QVERIFY(r.robot);
    const BipedDescription& b = r.robot->biped;
    QVERIFY(std::abs(b.thigh.length - std::hypot(0.01, 0.10)) < 1e-12);
    QVERIFY(std::abs(b.shank.length - std::hypot(0.01, 0.12)) < 1e-12);
    QVERIFY(std::abs(b.foot.ankleHeight - 0.0475) < 1e-12);  // box centre 0.035 below, half height 0.0125
    QVERIFY(std::abs(b.foot.heel - 0.045) < 1e-12);          // box 0.14 long, centred 0.025 ahead
    QVERIFY(std::abs(b.foot.toe - 0.095) < 1e-12);
    QVERIFY(std::abs(b.torso.length - 0.34) < 1e-12);  // hips 0.05 below the torso frame, head top 0.29 above
    // Masses: torso 0.8 + head 0.1 + hip yaw and roll brackets 4 x 0.05 + arms 2 x (0.08 + 0.06).
    QVERIFY(std::abs(b.torso.mass - 1.38) < 1e-12);
    QVERIFY(std::abs(b.thigh.mass - 0.25) < 1e-12);
    QVERIFY(std::abs(b.shank.mass - 0.18) < 1e-12);
    QVERIFY(std::abs(b.foot.mass - 0.15) < 1e-12);  // ankle bracket 0.03 + foot 0.12
    QVERIFY(std::abs(r.projection.urdfMass - 2.54) < 1e-12);
    QVERIFY(std::abs(b.torso.mass + 2 * (b.thigh.mass + b.shank.mass + b.foot.mass) - 2.54) < 1e-12);
    // The thigh COM (0.005 ahead, 0.05 down) on the thigh's axis (0.01, -0.1).
    QVERIFY(std::abs(b.thigh.comOffset - (0.005 * 0.01 + 0.05 * 0.1) / std::hypot(0.01, 0.1)) < 1e-12);
    // Limits in GaitSwarm's sense with the zero offsets; the right ankle's range is narrower: the intersection.
    const HandFrame h = biped12Frame();
    QVERIFY(std::abs(b.hip.minRad - (-0.9 + h.zero[0])) < 1e-12 && std::abs(b.hip.maxRad - (1.6 + h.zero[0])) < 1e-12);
    QVERIFY(std::abs(b.knee.minRad - (-2.3 + h.zero[1])) < 1e-12 && std::abs(b.knee.maxRad - h.zero[1]) < 1e-12);
    QVERIFY(std::abs(b.ankle.minRad - (-0.8 + h.zero[2])) < 1e-12);
    QVERIFY(std::abs(b.ankle.maxRad - (0.6 + h.zero[2])) < 1e-12);
    QCOMPARE(r.warnings.filter(QStringLiteral("the ankle ranges differ")).size(), 1);
    for (int i = 0; i < 6; ++i) {
        QCOMPARE(r.projection.joints[size_t(i)].urdfJoint, h.joints[i]);
        QCOMPARE(r.projection.joints[size_t(i)].sign, h.sign[size_t(i)]);
        QVERIFY(std::abs(r.projection.joints[size_t(i)].zeroOffset - h.zero[size_t(i)]) < 1e-12);
    }
    // Yaw and roll frozen and listed; the arms' lateral joints are no leg's.
    QCOMPARE(r.frozen.size(), 6);
    QVERIFY(r.frozen.contains(QStringLiteral("l_hip_yaw (revolute, left leg)")));
    QVERIFY(r.frozen.contains(QStringLiteral("r_ankle_roll (revolute, right leg)")));
    QVERIFY((r.legs->forward - h.forward).norm() < 1e-12);
    QVERIFY((r.legs->up - h.up).norm() < 1e-12);
    QVERIFY((r.legs->left - Eigen::Vector3d(-std::sin(kHalfTurn / 6), 0, -std::cos(kHalfTurn / 6))).norm() < 1e-12);
    QVERIFY(std::abs(r.projection.legs[0].thighLateral - 0.005) < 1e-12);
}

void TestUrdf::forwardKinematicsMatchesTheUrdf_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("robot");
    QTest::addRow("planar6") << "planar6.urdf" << 0;
    QTest::addRow("meshfoot") << "meshfoot.urdf" << 0;
    QTest::addRow("biped12 (Y up, rotated root)") << "biped12.urdf" << 1;
}

void TestUrdf::forwardKinematicsMatchesTheUrdf()
{
    QFETCH(QString, file);
    QFETCH(int, robot);
    const HandFrame h = robot == 0 ? planarFrame() : biped12Frame();
    const UrdfImport r = imported(file);
    QVERIFY(r.robot);
    const urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile((kDir + file).toStdString());
    QVERIFY(m);
    const auto model = makeModel(*r.robot, Side::Left);
    const BipedDescription& b = r.robot->biped;
    const double lo[3] = {b.hip.minRad, b.knee.minRad, b.ankle.minRad},
                 hi[3] = {b.hip.maxRad, b.knee.maxRad, b.ankle.maxRad};
    std::mt19937 rng(20);
    double worst = 0.0;
    for (int trial = 0; trial < 50; ++trial) {
        Eigen::VectorXd q(6);
        std::map<std::string, double> urdfQ;
        for (int i = 0; i < 6; ++i) {
            q[i] = std::uniform_real_distribution<double>(lo[i % 3], hi[i % 3])(rng);
            urdfQ[h.joints[i].toStdString()] = (q[i] - h.zero[size_t(i)]) / h.sign[size_t(i)];
        }
        const auto frames = urdfFk(*m, urdfQ);
        const KinematicModel::Pose pose = model->pose(q);
        const double torsoPitch = pose.angles.at(size_t(model->angleNames().indexOf(QStringLiteral("torso_pitch"))));
        const Eigen::Rotation2Dd upright(-torsoPitch);
        const Eigen::Vector2d hip = pose.point(*model, QStringLiteral("hip"));
        for (int s = 0; s < 2; ++s) {
            const QString side = s == 0 ? QStringLiteral("left_") : QStringLiteral("right_");
            const auto jointAt = [&](int k) {
                const urdf::JointConstSharedPtr j = m->getJoint(h.joints[3 * s + k].toStdString());
                return frames.at(j->child_link_name).translation();
            };
            const Eigen::Vector3d urdfHip = jointAt(0);
            const Eigen::Isometry3d& foot = frames.at(h.foot[s].toStdString());
            const std::pair<QString, Eigen::Vector3d> points[] = {
                {"knee", jointAt(1)}, {"ankle", jointAt(2)}, {"foot", foot * h.sole[s]}, {"toe", foot * h.toe[s]}};
            for (const auto& [name, p] : points) {
                const Eigen::Vector2d ours = upright * (pose.point(*model, side + name) - hip);
                const double e = (ours - onPlane(h, p, urdfHip)).norm();
                worst = std::max(worst, e);
                QVERIFY2(e < 1e-9,
                         qPrintable(QStringLiteral("%1%2 off by %3 m at trial %4").arg(side, name).arg(e).arg(trial)));
            }
        }
    }
    qInfo("%s: worst point error %.3g m over 50 poses", qPrintable(file), worst);
}

void TestUrdf::meshFeet()
{
    const UrdfImport box = imported("planar6.urdf");
    const UrdfImport stl = imported("meshfoot.urdf");  // package://gs_test/meshes/foot.stl next to the URDF
    QVERIFY(box.robot && stl.robot);
    QVERIFY(std::abs(stl.robot->biped.foot.ankleHeight - 0.04) < 1e-9);
    QVERIFY(std::abs(stl.robot->biped.foot.heel - 0.04) < 1e-9);
    QVERIFY(std::abs(stl.robot->biped.foot.toe - 0.08) < 1e-9);
    QVERIFY2(stl.warnings.isEmpty(), qPrintable(stl.warnings.join('\n')));
    // The OBJ lies under pkgroot/: without --package-path the toe and heel frames place the sole, with a warning.
    const UrdfImport lost = imported("objfoot.urdf");
    QVERIFY(lost.robot);
    QVERIFY(lost.warnings.filter(QStringLiteral("mesh \"package://gs_feet/meshes/foot.obj\" not found")).size() == 1);
    QVERIFY(lost.warnings.filter(QStringLiteral("foot \"l_foot\": no collision shape the import can bound")).size() ==
            1);
    QVERIFY(!lost.projection.legs[0].soleFromGeometry);
    QVERIFY(std::abs(lost.robot->biped.foot.toe - 0.08) < 1e-12);
    UrdfImportOptions o;
    o.packagePaths = {kDir + "pkgroot"};
    const UrdfImport found = imported("objfoot.urdf", o);
    QVERIFY(found.robot);
    QVERIFY2(found.warnings.isEmpty(), qPrintable(found.warnings.join('\n')));
    QVERIFY(found.projection.legs[0].soleFromGeometry);
    QVERIFY(std::abs(found.robot->biped.foot.ankleHeight - 0.04) < 1e-12);
    QVERIFY(std::abs(found.robot->biped.foot.heel - 0.04) < 1e-12);
}

void TestUrdf::meshBoxes()
{
    QString why;
    const std::vector<Eigen::Vector3f> tri = {{0, 0, 0},  {1, -2, 3}, {-0.5f, 4, 0.25f},
                                              {2, 0, -1}, {0, 0, 0},  {0, 1, 0}};
    const auto bin = meshBox(binaryStl(tri), "stl", &why);
    QVERIFY2(bin, qPrintable(why));
    QCOMPARE(bin->min(), Eigen::Vector3d(-0.5, -2, -1));
    QCOMPARE(bin->max(), Eigen::Vector3d(2, 4, 3));
    const auto ascii = meshBox("solid a\nfacet normal 0 0 1\nouter loop\nvertex 1 2 3\nvertex -1 0 5\nvertex 0 0 0\n"
                               "endloop\nendfacet\nendsolid a\n",
                               "stl", &why);
    QVERIFY(ascii);
    QCOMPARE(ascii->min(), Eigen::Vector3d(-1, 0, 0));
    QCOMPARE(ascii->max(), Eigen::Vector3d(1, 2, 5));
    const auto obj = meshBox("# c\nv 0.5 1 2\nvn 9 9 9\nv -3 0 1\nf 1 2 1\n", "obj", &why);
    QVERIFY(obj);
    QCOMPARE(obj->min(), Eigen::Vector3d(-3, 0, 1));
    QCOMPARE(obj->max(), Eigen::Vector3d(0.5, 1, 2));
    QVERIFY(!meshBox("v 1 nan 2\n", "obj", &why));
    QCOMPARE(why, QStringLiteral("line 1: \"v 1 nan 2\" is not a vertex of three finite numbers"));
    QVERIFY(!meshBox("solid empty\nendsolid empty\n", "stl", &why));
    QCOMPARE(why, QStringLiteral("no vertex"));
    QVERIFY(!meshBox("<COLLADA/>", "dae", &why));
    QCOMPARE(why, QStringLiteral("the import bounds STL and OBJ meshes only, not .dae"));
}

void TestUrdf::meshPaths()
{
    const QStringList c = meshCandidates("package://pkg/meshes/f.stl", "/a/robot/urdf", {"/p"});
    QCOMPARE(c, (QStringList{"/p/pkg/meshes/f.stl", "/p/meshes/f.stl", "/a/robot/urdf/pkg/meshes/f.stl",
                             "/a/robot/urdf/meshes/f.stl", "/a/robot/pkg/meshes/f.stl", "/a/robot/meshes/f.stl"}));
    QCOMPARE(meshCandidates("file:///abs/f.stl", "/a", {}), QStringList{"/abs/f.stl"});
    QCOMPARE(meshCandidates("meshes/f.obj", "/a", {}), QStringList{"/a/meshes/f.obj"});
}

void TestUrdf::refusals_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("map");
    QTest::addColumn<QString>("message");
    QTest::addRow("xacro") << "robot.urdf.xacro"
                           << ""
                           << "robot.urdf.xacro: a xacro file (the element <xacro:property> at line 4): expand it "
                              "first: `xacro robot.urdf.xacro > robot.urdf`";
    QTest::addRow("malformed XML") << "broken.urdf"
                                   << ""
                                   << "broken.urdf: not a URDF robot urdfdom can read: Error reading end tag.; "
                                      "malformed XML at line 5, column 8: Opening and ending tag mismatch.";
    QTest::addRow("not a URDF") << "../arm.json"
                                << ""
                                << "arm.json: not a URDF robot urdfdom can read: Error document empty.; malformed XML "
                                   "at line 1, column 1: Start tag expected.";
    QTest::addRow("an STL file") << "meshes/foot.stl"
                                 << ""
                                 << "foot.stl: not a URDF robot urdfdom can read: ";
    QTest::addRow("two pitch joints")
        << "twopitch.urdf"
        << ""
        << "twopitch.urdf: the left leg from \"pelvis\" to \"l_foot\" has 2 pitch joint(s) (\"l_hip\", \"l_ankle\"), "
           "joints whose axis lies within 10 degrees of the lateral axis: GaitSwarm needs exactly three (hip, knee, "
           "ankle); name them with --map";
    QTest::addRow("continuous pitch joint")
        << "continuous.urdf"
        << ""
        << "continuous.urdf: joint \"r_knee\" of the right leg from \"pelvis\" to \"r_foot\" is a continuous pitch "
           "joint (axis (0.000, 1.000, 0.000) in the world): a GaitSwarm joint needs limits, make it revolute";
    QTest::addRow("prismatic joint")
        << "prismatic.urdf"
        << ""
        << "prismatic.urdf: joint \"l_knee\" of the left leg from \"pelvis\" to \"l_foot\" is prismatic: a planar leg "
           "has revolute joints only";
    QTest::addRow("no mass") << "massless.urdf"
                             << ""
                             << "massless.urdf: no link has a mass (no <inertial><mass> anywhere): GaitSwarm needs "
                                "the masses";
    QTest::addRow("four legs") << "quad.urdf"
                               << ""
                               << "quad.urdf: more than two legs: link \"l_foot\" reaches as low as the feet "
                                  "\"hl_foot\" and \"hr_foot\" (0.0 mm "
                                  "above their soles at the zero pose); GaitSwarm imports bipeds";
    QTest::addRow("map: no such joint") << "planar6.urdf"
                                        << "left_hip=nope"
                                        << "planar6.urdf: --map left_hip=nope: the URDF has no joint \"nope\"";
    QTest::addRow("map: not a GaitSwarm joint")
        << "planar6.urdf"
        << "left_elbow=l_hip"
        << "planar6.urdf: --map: \"left_elbow\" is not a GaitSwarm joint (expected one of: left_hip, left_knee, "
           "left_ankle, right_hip, right_knee, right_ankle)";
    QTest::addRow("map: off the leg") << "planar6.urdf"
                                      << "left_hip=l_hip,left_knee=r_knee"
                                      << "--map left_knee=r_knee: joint \"r_knee\" is not on the left leg";
}

void TestUrdf::refusals()
{
    QFETCH(QString, file);
    QFETCH(QString, map);
    QFETCH(QString, message);
    UrdfImportOptions o;
    for (const QString& item : map.split(',', Qt::SkipEmptyParts))
        o.map.insert(item.section('=', 0, 0), item.section('=', 1));
    const UrdfImport r = importUrdf(kDir + file, o);
    QVERIFY(!r.robot);
    QVERIFY2(r.refusal.contains(message), qPrintable(r.refusal));
}

void TestUrdf::hostileNumbersAreRefused_data()
{
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("message");
    // urdfdom logs "not a float" and returns the model without that <inertial>: the thigh's mass would vanish.
    QTest::addRow("mass nan")
        << R"(<mass value="0.2"/>)"
        << R"(<mass value="nan"/>)"
        << "t.urdf: urdfdom could not read all of it: Inertial: mass [nan] is not a float; Could not "
           "parse inertial element for Link [l_thigh]";
    QTest::addRow("mass negative") << R"(<mass value="0.2"/>)"
                                   << R"(<mass value="-0.2"/>)"
                                   << "t.urdf: link \"l_thigh\": <inertial><mass value> = -0.2: a mass must be a "
                                      "finite number of kg, 0 or more";
    QTest::addRow("limit reversed") << R"(lower="-1.5" upper="1.0")"
                                    << R"(lower="1.0" upper="-1.5")"
                                    << "t.urdf: joint \"l_hip\": <limit lower=\"1\" upper=\"-1.5\">: lower is "
                                       "above upper (rad)";
}

void TestUrdf::hostileNumbersAreRefused()
{
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = dir.filePath("t.urdf");
    QVERIFY(writePlanar6With(from, to, path, 1));
    const UrdfImport r = importUrdf(path, {});
    QVERIFY2(!r.robot, "imported");
    QVERIFY2(r.refusal.endsWith(message), qPrintable(r.refusal));
}

void TestUrdf::servoLimitsAreMovedIntoTheRobotFileRange()
{
    // Placeholders real exporters write: velocity 100 rad/s (5730 deg/s), effort 3000 N m; and a ten-times-too-small
    // effort. The robot file takes [1, 3600] deg/s and [0.01, 1000] N m (a full-size robot's 300 N m fit).
    QTemporaryDir dir;
    const QString path = dir.filePath("t.urdf");
    QVERIFY(writePlanar6With(R"(effort="2.5" velocity="5.0")", R"(effort="3000" velocity="100")", path, 1));
    QVERIFY(writePlanar6With(R"(effort="1.5" velocity="6.0")", R"(effort="0.001" velocity="6.0")", path, 1, path));
    const UrdfImport r = importUrdf(path, {});
    QVERIFY2(r.robot, qPrintable(r.refusal));
    const ServoCalibration& hip = r.robot->calibration[0];
    QCOMPARE(hip.maxSpeed, 3600.0 * kHalfTurn / 180.0);
    QCOMPARE(hip.stallTorque, 1000.0);
    QCOMPARE(r.robot->calibration[2].stallTorque, 0.01);
    QCOMPARE(r.robot->calibration[3].stallTorque, 2.5);  // the right hip, as written
    QVERIFY2(r.warnings.contains(R"(joint "l_hip": <limit velocity="100"> is 5729.58 deg/s, outside what a robot file )"
                                 R"(takes [1, 3600] deg/s: 3600 deg/s used; the stream slows every step faster than )"
                                 R"(that: the servo is slower than the URDF says)"),
             qPrintable(r.warnings.join('\n')));
    QVERIFY(
        r.warnings.contains(R"(joint "l_ankle": <limit effort="0.001"> is 0.001 N m, outside what a robot file )"
                            R"(takes [0.01, 1000] N m: 0.01 N m used; the simulation and the torque check take the )"
                            R"(servo as stronger than the URDF says)"));
    QCOMPARE(saveRobotFile(*r.robot, dir.filePath("t.json")), QString());
    QVERIFY(loadRobotFile(dir.filePath("t.json")).robot);
}

void TestUrdf::rangesPastATurnAreNarrowed()
{
    // Exporters write +-7 rad (401 deg) for joints that are free in practice; a robot file takes [-360, 360] deg and a
    // 360-degree servo a turn. Both hips: the import keeps [-180, 180] deg and says so (it was refused as
    // "joints.hip.min_deg = -401.070456592").
    QTemporaryDir dir;
    const QString path = dir.filePath("t.urdf");
    QVERIFY(writePlanar6With(R"(lower="-1.5" upper="1.0")", R"(lower="-7" upper="7")", path, 2));
    const UrdfImport r = importUrdf(path, {});
    QVERIFY2(r.robot, qPrintable(r.refusal));
    QCOMPARE(r.robot->biped.hip.minRad, -kHalfTurn);
    QCOMPARE(r.robot->biped.hip.maxRad, kHalfTurn);
    QCOMPARE(r.robot->biped.knee.minRad, -2.2);  // as written: every axis +y, sign -1
    QVERIFY2(
        r.warnings.contains("the hip range [-401.07, 401.07] deg is more than a turn: narrowed to [-180, 180] deg"),
        qPrintable(r.warnings.join('\n')));
    QCOMPARE(saveRobotFile(*r.robot, dir.filePath("t.json")), QString());
    QVERIFY(loadRobotFile(dir.filePath("t.json")).robot);
}

void TestUrdf::mapOverridesTheDetection()
{
    // twopitch.urdf's left knee turns about x: named with --map, it is taken (and the import says so).
    UrdfImportOptions o;
    o.map.insert("left_knee", "l_knee");
    const UrdfImport r = imported("twopitch.urdf", o);
    QVERIFY(r.robot);
    QCOMPARE(r.projection.joints[1].urdfJoint, QStringLiteral("l_knee"));
    QVERIFY(r.projection.joints[1].why.startsWith(QStringLiteral("--map")));
    QVERIFY(r.projection.joints[0].why.contains(QStringLiteral("0.0 degrees from the lateral axis")));
    // The feet tell the sides: a full map with the sides swapped would turn the robot round, and is refused.
    UrdfImportOptions swapped;
    const QStringList names = {"r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle"};
    for (int i = 0; i < 6; ++i)
        swapped.map.insert(QLatin1String(kBipedJointNames[size_t(i)]), names[i]);
    const UrdfImport s = importUrdf(kDir + "planar6.urdf", swapped);
    QVERIFY(!s.robot);
    QVERIFY2(s.refusal.contains(R"(--map left_hip=r_hip: joint "r_hip" is not on the left leg)"),
             qPrintable(s.refusal));
}

void TestUrdf::legChoice()
{
    // biped12's legs agree; the mean, the left and the right give the same lengths.
    UrdfImportOptions left, right;
    left.leg = LegChoice::Left;
    right.leg = LegChoice::Right;
    const UrdfImport m = imported("biped12.urdf"), l = imported("biped12.urdf", left),
                     r = imported("biped12.urdf", right);
    QVERIFY(m.robot && l.robot && r.robot);
    QVERIFY(std::abs(l.robot->biped.thigh.length - r.robot->biped.thigh.length) < 1e-12);
    QCOMPARE(m.robot->biped.thigh.mass, l.robot->biped.thigh.mass);
}

void TestUrdf::sideOfNames_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("side");
    QTest::addRow("l_hip") << "l_hip" << 1;
    QTest::addRow("left_knee") << "left_knee" << 1;
    QTest::addRow("hip_L") << "hip_L" << 1;
    QTest::addRow("LAnklePitch") << "LAnklePitch" << 1;
    QTest::addRow("r_hip") << "r_hip" << -1;
    QTest::addRow("RightFoot") << "RightFoot" << -1;
    QTest::addRow("knee_R") << "knee_R" << -1;
    QTest::addRow("leg (no side)") << "leg" << 0;
    QTest::addRow("roll (no side)") << "hip_roll" << 0;
}

void TestUrdf::sideOfNames()
{
    QFETCH(QString, name);
    QFETCH(int, side);
    QCOMPARE(sideOfName(name), side);
}

void TestUrdf::roundTripsAndWalks_data()
{
    QTest::addColumn<QString>("file");
    QTest::addRow("planar6") << "planar6.urdf";
    QTest::addRow("biped12") << "biped12.urdf";
    QTest::addRow("meshfoot") << "meshfoot.urdf";
}

void TestUrdf::roundTripsAndWalks()
{
    QFETCH(QString, file);
    const UrdfImport r = imported(file);
    QVERIFY(r.robot);
    QTemporaryDir dir;
    const QString path = dir.filePath("robot.json");
    QCOMPARE(saveRobotFile(*r.robot, path), QString());
    const RobotLoad back = loadRobotFile(path);
    QVERIFY2(back.robot, qPrintable(back.error));
    QVERIFY(std::abs(back.robot->biped.thigh.length - r.robot->biped.thigh.length) < 1e-15);
    GaitParameters g;  // one short step: the walk must generate, its quality is the gait's business
    g.steps = 1;
    g.rate = 50.0;
    g.settle = 0.2;
    const GaitOutcome o = generateGait(*back.robot, g);
    QVERIFY2(o.gait, qPrintable(o.error));
    QVERIFY(!o.gait->frames.empty());
}

QTEST_GUILESS_MAIN(TestUrdf)
#include "tst_urdf.moc"
