#include "io/robotfile.h"

#include "base/enumnames.h"
#include "base/units.h"
#include "io/fileio.h"
#include "io/jsonreader.h"
#include "kinematics/robotvalidation.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace gs {

// The reader checks the structure (objects, arrays, keys, types) and stops at the first structural problem;
// validate(const RobotDescription&) then checks every rule and reports every problem.

namespace {

using J = JsonReader;

JointSpec readJoint(J& r, const QJsonObject& o, const QString& path, const QString& fixedName)
{
    if (fixedName.isEmpty())
        r.onlyKeys(o, path, {"name", "min_deg", "max_deg"});
    else
        r.onlyKeys(o, path, {"min_deg", "max_deg"});  // the name is given by the place (biped, calibration)
    JointSpec j;
    j.name = fixedName.isEmpty() ? r.name(o, "name", path) : fixedName;
    j.minRad = degToRad(r.number(o, "min_deg", path));
    j.maxRad = degToRad(r.number(o, "max_deg", path));
    return j;
}

Segment readSegment(J& r, const QJsonObject& root, const char* key)
{
    const QString path = QString::fromLatin1(key);
    const QJsonObject o = r.object(root, key, QString());
    r.onlyKeys(o, path, {"length", "mass", "com"});
    return {r.number(o, "length", path), r.number(o, "mass", path), r.number(o, "com", path)};
}

Eigen::Vector2d readVector2(J& r, const QJsonObject& o, const char* key, const QString& path)
{
    const QString p = J::join(path, QString::fromLatin1(key));
    const QJsonArray a = r.array(o, key, path);
    if (r.ok() && a.size() != 2)
        r.fail(p, QJsonValue(a), QStringLiteral("must be [x, y] (two numbers, metres)"));
    if (!r.ok())
        return Eigen::Vector2d::Zero();
    return {r.numberAt(a[0], J::index(p, 0)), r.numberAt(a[1], J::index(p, 1))};
}

/// Each element of root[key] as an object, with its path.
template <typename F>
void forEachObject(J& r, const QJsonObject& root, const char* key, F&& read)
{
    if (!root.contains(QLatin1String(key)))
        return;
    const QJsonArray a = r.array(root, key, QString());
    for (qsizetype i = 0; r.ok() && i < a.size(); ++i) {
        const QString path = J::index(QString::fromLatin1(key), i);
        if (!a[i].isObject()) {
            r.fail(path, a[i], QStringLiteral("must be an object"));
            return;
        }
        read(a[i].toObject(), path);
    }
}

std::vector<PointMass> readPointMasses(J& r, const QJsonObject& root)
{
    std::vector<PointMass> out;
    forEachObject(r, root, "point_masses", [&](const QJsonObject& o, const QString& path) {
        r.onlyKeys(o, path, {"name", "at", "mass"});
        out.push_back({r.name(o, "name", path), r.name(o, "at", path), r.number(o, "mass", path)});
    });
    return out;
}

ServoFamily readFamily(J& r, const QJsonObject& o, const QString& path, ServoFamily fallback)
{
    if (!o.contains(QLatin1String("servo")))
        return fallback;
    const QString name = r.string(o, "servo", path);
    const auto f = enumFromName<ServoFamily>(name, kServoFamilyNames);
    if (r.ok() && !f)
        r.fail(J::join(path, QStringLiteral("servo")), o.value(QLatin1String("servo")),
               QStringLiteral("expected one of: pwm, dxl_ax, dxl_x"));
    return f.value_or(fallback);
}

std::vector<ServoCalibration> readCalibration(J& r, const QJsonObject& root, ServoFamily family)
{
    std::vector<ServoCalibration> out;
    forEachObject(r, root, "calibration", [&](const QJsonObject& o, const QString& path) {
        r.onlyKeys(o, path,
                   {"joint", "servo_id", "offset_deg", "direction", "min_deg", "max_deg", "servo", "pulse_0_us",
                    "pulse_180_us", "max_speed_deg_s", "stall_torque_nm"});
        ServoCalibration c;
        c.joint = r.name(o, "joint", path);
        c.servoId = r.integer(o, "servo_id", path);
        c.offsetRad = degToRad(r.number(o, "offset_deg", path));
        c.direction = r.integer(o, "direction", path);
        c.minRad = degToRad(r.number(o, "min_deg", path));
        c.maxRad = degToRad(r.number(o, "max_deg", path));
        c.family = readFamily(r, o, path, family);
        c.pulseAt0Us = r.optionalNumber(o, "pulse_0_us", path).value_or(c.pulseAt0Us);
        c.pulseAt180Us = r.optionalNumber(o, "pulse_180_us", path).value_or(c.pulseAt180Us);
        if (const auto v = r.optionalNumber(o, "max_speed_deg_s", path))
            c.maxSpeed = degToRad(*v);
        c.stallTorque = r.optionalNumber(o, "stall_torque_nm", path).value_or(c.stallTorque);
        out.push_back(c);
    });
    return out;
}

void readChain(J& r, const QJsonObject& root, RobotDescription& robot)
{
    r.onlyKeys(
        root, QString(),
        {"format", "version", "name", "type", "source", "servo", "base", "links", "point_masses", "calibration"});
    ChainDescription& c = robot.chain;
    if (root.contains(QLatin1String("base")))
        c.base = readVector2(r, root, "base", QString());
    const QJsonArray links = r.array(root, "links", QString());
    if (r.ok() && links.size() > kMaxChainLinks)  // refused before reading: the work stays bounded
        r.fail(QStringLiteral("links"), QJsonValue(links),
               QStringLiteral("a chain may have at most %1 links").arg(kMaxChainLinks));
    for (qsizetype i = 0; r.ok() && i < links.size(); ++i) {
        const QString path = J::index(QStringLiteral("links"), i);
        if (!links[i].isObject()) {
            r.fail(path, links[i], QStringLiteral("must be an object"));
            break;
        }
        const QJsonObject o = links[i].toObject();
        r.onlyKeys(o, path, {"length", "mass", "com", "joint"});
        ChainLink l;
        l.length = r.number(o, "length", path);
        l.mass = r.number(o, "mass", path);
        l.comOffset = r.optionalNumber(o, "com", path).value_or(0.5 * l.length);
        l.joint = readJoint(r, r.object(o, "joint", path), J::join(path, QStringLiteral("joint")), QString());
        c.links.push_back(l);
    }
    c.pointMasses = readPointMasses(r, root);
}

void readBiped(J& r, const QJsonObject& root, RobotDescription& robot)
{
    r.onlyKeys(root, QString(),
               {"format", "version", "name", "type", "source", "servo", "torso", "thigh", "shank", "foot", "joints",
                "point_masses", "calibration"});
    BipedDescription& b = robot.biped;
    b.torso = readSegment(r, root, "torso");
    b.thigh = readSegment(r, root, "thigh");
    b.shank = readSegment(r, root, "shank");
    const QJsonObject f = r.object(root, "foot", QString());
    const QString fp = QStringLiteral("foot");
    r.onlyKeys(f, fp, {"ankle_height", "heel", "toe", "mass", "com"});
    b.foot.ankleHeight = r.number(f, "ankle_height", fp);
    b.foot.heel = r.number(f, "heel", fp);
    b.foot.toe = r.number(f, "toe", fp);
    b.foot.mass = r.number(f, "mass", fp);
    b.foot.com = readVector2(r, f, "com", fp);
    const QJsonObject j = r.object(root, "joints", QString());
    const QString jp = QStringLiteral("joints");
    r.onlyKeys(j, jp, {"hip", "knee", "ankle"});
    b.hip = readJoint(r, r.object(j, "hip", jp), QStringLiteral("joints.hip"), QStringLiteral("hip"));
    b.knee = readJoint(r, r.object(j, "knee", jp), QStringLiteral("joints.knee"), QStringLiteral("knee"));
    b.ankle = readJoint(r, r.object(j, "ankle", jp), QStringLiteral("joints.ankle"), QStringLiteral("ankle"));
    b.pointMasses = readPointMasses(r, root);
}

QJsonArray vec(const Eigen::Vector2d& v) { return QJsonArray{v.x(), v.y()}; }
QJsonObject jointJson(const JointSpec& j, bool withName)
{
    QJsonObject o{{QStringLiteral("min_deg"), radToDeg(j.minRad)}, {QStringLiteral("max_deg"), radToDeg(j.maxRad)}};
    if (withName)
        o.insert(QStringLiteral("name"), j.name);
    return o;
}
QJsonObject segmentJson(const Segment& s)
{
    return {
        {QStringLiteral("length"), s.length}, {QStringLiteral("mass"), s.mass}, {QStringLiteral("com"), s.comOffset}};
}
}  // namespace

RobotLoad parseRobot(const QJsonObject& root, const QString& fileLabel, const QString& path)
{
    J r(fileLabel, path);
    RobotLoad out;
    r.header(root, "gaitswarm-robot", kRobotFormatVersion);
    RobotDescription robot;
    robot.name = r.name(root, "name", QString());
    const QString type = r.string(root, "type", QString());
    if (r.ok() && root.contains(QLatin1String("source")))
        robot.source = r.text(root, "source", QString());
    const ServoFamily family = readFamily(r, root, QString(), ServoFamily::Pwm);
    if (r.ok()) {
        if (type == QLatin1String("chain")) {
            robot.type = RobotType::Chain;
            readChain(r, root, robot);
        } else if (type == QLatin1String("biped")) {
            robot.type = RobotType::Biped;
            readBiped(r, root, robot);
        } else {
            r.fail(QStringLiteral("type"), QJsonValue(type),
                   QStringLiteral("unknown robot type (expected \"chain\" or \"biped\")"));
        }
    }
    if (r.ok())
        robot.calibration = readCalibration(r, root, family);
    if (!r.ok()) {
        out.error = r.error();
        return out;
    }
    out.errors = validate(robot);
    if (!out.errors.empty()) {
        out.error = formatErrors(out.errors, fileLabel, path);
        out.errors = prefixed(out.errors, path);
        return out;
    }
    out.robot = std::move(robot);
    return out;
}

RobotLoad parseRobot(const QByteArray& json, const QString& fileLabel)
{
    J r(fileLabel);
    const std::optional<QJsonObject> root = r.parse(json);
    if (!root)
        return RobotLoad{std::nullopt, r.error(), {}};
    return parseRobot(*root, fileLabel, QString());
}

RobotLoad loadRobotFile(const QString& path)
{
    QByteArray data;
    if (QString e = readWholeFile(path, data); !e.isEmpty())
        return RobotLoad{std::nullopt, e, {}};
    return parseRobot(data, path);
}

RobotDescription defaultRobot()
{
    static const RobotDescription robot = [] {  // read once (thread-safe), then copied
        RobotLoad l = loadRobotFile(QString::fromLatin1(kDefaultRobotResource));
        Q_ASSERT_X(l.robot, "defaultRobot", qPrintable(l.error));  // a build defect, caught by the tests
        return l.robot.value_or(RobotDescription{});
    }();
    return robot;
}

QJsonObject robotToJson(const RobotDescription& robot)
{
    QJsonObject o{{QStringLiteral("format"), QStringLiteral("gaitswarm-robot")},
                  {QStringLiteral("version"), kRobotFormatVersion},
                  {QStringLiteral("name"), robot.name}};
    if (!robot.source.isEmpty())
        o.insert(QStringLiteral("source"), robot.source);
    std::vector<PointMass> pms;
    if (robot.type == RobotType::Chain) {
        o.insert(QStringLiteral("type"), QStringLiteral("chain"));
        o.insert(QStringLiteral("base"), vec(robot.chain.base));
        QJsonArray links;
        for (const ChainLink& l : robot.chain.links)
            links.append(QJsonObject{{QStringLiteral("length"), l.length},
                                     {QStringLiteral("mass"), l.mass},
                                     {QStringLiteral("com"), l.comOffset},
                                     {QStringLiteral("joint"), jointJson(l.joint, true)}});
        o.insert(QStringLiteral("links"), links);
        pms = robot.chain.pointMasses;
    } else {
        const BipedDescription& b = robot.biped;
        o.insert(QStringLiteral("type"), QStringLiteral("biped"));
        o.insert(QStringLiteral("torso"), segmentJson(b.torso));
        o.insert(QStringLiteral("thigh"), segmentJson(b.thigh));
        o.insert(QStringLiteral("shank"), segmentJson(b.shank));
        o.insert(QStringLiteral("foot"), QJsonObject{{QStringLiteral("ankle_height"), b.foot.ankleHeight},
                                                     {QStringLiteral("heel"), b.foot.heel},
                                                     {QStringLiteral("toe"), b.foot.toe},
                                                     {QStringLiteral("mass"), b.foot.mass},
                                                     {QStringLiteral("com"), vec(b.foot.com)}});
        o.insert(QStringLiteral("joints"), QJsonObject{{QStringLiteral("hip"), jointJson(b.hip, false)},
                                                       {QStringLiteral("knee"), jointJson(b.knee, false)},
                                                       {QStringLiteral("ankle"), jointJson(b.ankle, false)}});
        pms = b.pointMasses;
    }
    if (!pms.empty()) {
        QJsonArray a;
        for (const PointMass& pm : pms)
            a.append(QJsonObject{
                {QStringLiteral("name"), pm.name}, {QStringLiteral("at"), pm.at}, {QStringLiteral("mass"), pm.mass}});
        o.insert(QStringLiteral("point_masses"), a);
    }
    if (!robot.calibration.empty()) {
        QJsonArray a;
        for (const ServoCalibration& c : robot.calibration) {
            QJsonObject e{{QStringLiteral("joint"), c.joint},
                          {QStringLiteral("servo_id"), c.servoId},
                          {QStringLiteral("offset_deg"), radToDeg(c.offsetRad)},
                          {QStringLiteral("direction"), c.direction},
                          {QStringLiteral("min_deg"), radToDeg(c.minRad)},
                          {QStringLiteral("max_deg"), radToDeg(c.maxRad)},
                          {QStringLiteral("servo"), enumName(c.family, kServoFamilyNames)},
                          {QStringLiteral("max_speed_deg_s"), radToDeg(c.maxSpeed)},
                          {QStringLiteral("stall_torque_nm"), c.stallTorque},
                          {QStringLiteral("pulse_0_us"), c.pulseAt0Us},
                          {QStringLiteral("pulse_180_us"), c.pulseAt180Us}};
            a.append(e);
        }
        o.insert(QStringLiteral("calibration"), a);
    }
    return o;
}

QString saveRobotFile(const RobotDescription& robot, const QString& path)
{
    return writeFileAtomically(path, QJsonDocument(robotToJson(robot)).toJson(QJsonDocument::Indented));
}

}  // namespace gs
