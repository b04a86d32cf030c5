#include "urdf/urdfreader.h"

#include "base/fielderror.h"
#include "base/plaintext.h"
#include "io/fileio.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <QFileInfo>
#include <QStringList>
#include <QXmlStreamReader>

#include <mutex>

namespace gs {

namespace {

/// Collects what urdfdom logs (through console_bridge) while one parse runs, instead of printing it.
class CollectingHandler : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
    {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
            messages << QString::fromStdString(text).trimmed();
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
            errors << QString::fromStdString(text).trimmed();
    }
    QStringList messages;
    QStringList errors;  ///< what urdfdom could not read, even when it returns a model
};

Eigen::Isometry3d toIsometry(const urdf::Pose& pose)
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const urdf::Rotation& r = pose.rotation;
    t.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    return t;
}

Eigen::Vector3d toVector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

UrdfShape toShape(const urdf::Collision& c)
{
    UrdfShape s;
    s.origin = toIsometry(c.origin);
    switch (c.geometry->type) {
    case urdf::Geometry::BOX:
        s.kind = UrdfShape::Kind::Box;
        s.size = toVector(static_cast<const urdf::Box&>(*c.geometry).dim);
        break;
    case urdf::Geometry::CYLINDER: {
        const auto& cyl = static_cast<const urdf::Cylinder&>(*c.geometry);
        s.kind = UrdfShape::Kind::Cylinder;
        s.size = Eigen::Vector3d(cyl.radius, cyl.length, 0.0);
        break;
    }
    case urdf::Geometry::SPHERE:
        s.kind = UrdfShape::Kind::Sphere;
        s.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*c.geometry).radius, 0.0, 0.0);
        break;
    case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(*c.geometry);
        s.kind = UrdfShape::Kind::Mesh;
        s.meshFile = QString::fromStdString(mesh.filename);
        s.scale = toVector(mesh.scale);
        break;
    }
    }
    return s;
}

UrdfJointType toType(int type)
{
    switch (type) {
    case urdf::Joint::REVOLUTE: return UrdfJointType::Revolute;
    case urdf::Joint::CONTINUOUS: return UrdfJointType::Continuous;
    case urdf::Joint::PRISMATIC: return UrdfJointType::Prismatic;
    case urdf::Joint::FLOATING: return UrdfJointType::Floating;
    case urdf::Joint::PLANAR: return UrdfJointType::Planar;
    default: return UrdfJointType::Fixed;
    }
}

UrdfLink toLink(const urdf::Link& l)
{
    UrdfLink link;
    link.name = QString::fromStdString(l.name);
    if (l.inertial) {
        link.mass = l.inertial->mass;
        // The inertial frame's rotation does not move its origin: the COM is the origin's position.
        link.com = toVector(l.inertial->origin.position);
    }
    for (const auto& c : l.collision_array)
        if (c && c->geometry)
            link.collisions.push_back(toShape(*c));
    return link;
}

UrdfJoint toJoint(const urdf::Joint& j, const UrdfDescription& d)
{
    UrdfJoint joint;
    joint.name = QString::fromStdString(j.name);
    joint.type = toType(j.type);
    joint.parent = d.linkIndex(QString::fromStdString(j.parent_link_name));
    joint.child = d.linkIndex(QString::fromStdString(j.child_link_name));
    joint.origin = toIsometry(j.parent_to_joint_origin_transform);
    const Eigen::Vector3d axis = toVector(j.axis);
    joint.axis = axis.norm() > 0.0 ? axis.normalized() : Eigen::Vector3d::UnitX();
    if (j.limits) {
        joint.hasLimits = true;
        joint.lower = j.limits->lower;
        joint.upper = j.limits->upper;
        joint.effort = j.limits->effort;
        joint.velocity = j.limits->velocity;
    }
    if (j.mimic)
        joint.mimics = QString::fromStdString(j.mimic->joint_name);
    return joint;
}

UrdfDescription toDescription(const urdf::ModelInterface& m, const QString& file)
{
    UrdfDescription d;
    d.name = QString::fromStdString(m.getName());
    d.file = file;
    for (const auto& [name, link] : m.links_)
        d.links.push_back(toLink(*link));
    for (const auto& [name, joint] : m.joints_) {
        d.joints.push_back(toJoint(*joint, d));
        const UrdfJoint& added = d.joints.back();
        const int index = int(d.joints.size()) - 1;
        d.links[size_t(added.child)].parentJoint = index;
        d.links[size_t(added.parent)].childJoints.push_back(index);
    }
    d.root = d.linkIndex(QString::fromStdString(m.getRoot()->name));
    return d;
}

/// robot.urdf.xacro and robot.xacro -> robot.urdf; robot.urdf -> robot.expanded.urdf.
QString expandedName(const QString& path)
{
    const QString name = QFileInfo(path).fileName();
    QString base = name.endsWith(QLatin1String(".xacro")) ? name.chopped(6) : name;
    if (base.endsWith(QLatin1String(".urdf")))
        base.chop(5);
    const QString out = base + QStringLiteral(".urdf");
    return out == name ? base + QStringLiteral(".expanded.urdf") : out;
}

/// Where malformed XML breaks (urdfdom's TinyXML message has no line): "line L, column C: reason", or empty.
QString xmlProblem(const QByteArray& text)
{
    QXmlStreamReader xml(text);
    while (!xml.atEnd())
        xml.readNext();
    if (!xml.hasError())
        return QString();
    return QStringLiteral("line %1, column %2: %3")
        .arg(xml.lineNumber())
        .arg(xml.columnNumber())
        .arg(xml.errorString());
}

/// Names are data (docs/urdf-import.md): a robot, link or joint name that is not printable text is refused, the
/// element named and the name shown escaped.
QString unprintableName(const UrdfDescription& d)
{
    const auto refusal = [](const char* element, const QString& name) -> QString {
        const QString why = nameProblem(name);
        return why.isEmpty() ? QString()
                             : QStringLiteral("<%1 name=%2>: %3").arg(QLatin1String(element), formatText(name), why);
    };
    QString bad = refusal("robot", d.name);
    for (size_t i = 0; bad.isEmpty() && i < d.links.size(); ++i)
        bad = refusal("link", d.links[i].name);
    for (size_t i = 0; bad.isEmpty() && i < d.joints.size(); ++i)
        bad = refusal("joint", d.joints[i].name);
    return bad;
}

/// What makes `text` a xacro file, judged by what an XML reader sees (elements, their namespace, attribute values),
/// never by text inside comments: a URDF that xacro generated keeps `<!-- <xacro:property .../> -->` lines. Empty for
/// plain URDF (and for malformed XML, which urdfdom then names).
QString xacroMark(const QByteArray& text)
{
    static const QLatin1String prefix("xacro:");
    QXmlStreamReader xml(text);
    xml.setNamespaceProcessing(false);  // an undeclared xacro: prefix is still seen, not an error
    while (!xml.atEnd() && xml.readNext() != QXmlStreamReader::Invalid) {
        if (xml.isCharacters() && xml.text().contains(QLatin1String("${")))
            return QStringLiteral("the xacro expression \"%1\" at line %2")
                .arg(xml.text().toString().simplified().left(60))
                .arg(xml.lineNumber());
        if (!xml.isStartElement())
            continue;
        const QString name = xml.qualifiedName().toString();
        const auto where = [&](const QString& what) {
            return QStringLiteral("%1 at line %2").arg(what).arg(xml.lineNumber());
        };
        if (name.startsWith(prefix))
            return where(QStringLiteral("the element <%1>").arg(name));
        for (const QXmlStreamAttribute& a : xml.attributes()) {
            const QString value = a.value().toString();
            if (a.qualifiedName().startsWith(QLatin1String("xmlns")) && value.contains(QLatin1String("wiki/xacro")))
                continue;  // declaring the namespace alone does not make a file xacro
            if (value.contains(QLatin1String("${")) || value.contains(QLatin1String("$(")))
                return where(QStringLiteral("the xacro expression %1=\"%2\" in <%3>")
                                 .arg(a.qualifiedName().toString(), value.left(60), name));
        }
    }
    return QString();
}

/// urdfdom logs through one global handler: one parse at a time.
std::mutex parseMutex;

}  // namespace

UrdfRead parseUrdf(const QByteArray& text, const QString& fileLabel)
{
    if (const QString xacro = xacroMark(text); !xacro.isEmpty())
        return {std::nullopt, QStringLiteral("%1: a xacro file (%2): expand it first: `xacro %3 > %4`")
                                  .arg(fileLabel, xacro, QFileInfo(fileLabel).fileName(), expandedName(fileLabel))};
    urdf::ModelInterfaceSharedPtr model;
    CollectingHandler handler;
    {
        const std::lock_guard lock(parseMutex);
        console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
        console_bridge::useOutputHandler(&handler);
        try {
            model = urdf::parseURDF(text.toStdString());
        } catch (const std::exception& e) {  // urdfdom throws on some malformed numbers
            handler.messages << QString::fromUtf8(e.what());
            model.reset();
        }
        console_bridge::useOutputHandler(previous);
    }
    if (!model || !model->getRoot()) {
        QStringList why = handler.messages;
        if (why.isEmpty())
            why << QStringLiteral("not a URDF file");
        if (const QString xml = xmlProblem(text); !xml.isEmpty())
            why << QStringLiteral("malformed XML at ") + xml;
        return {
            std::nullopt,
            QStringLiteral("%1: not a URDF robot urdfdom can read: %2").arg(fileLabel, why.join(QStringLiteral("; ")))};
    }
    // urdfdom skips an element it cannot read (an <inertial> whose mass is "nan", say) and still returns the
    // model: importing it would silently drop that link's mass.
    if (!handler.errors.isEmpty())
        return {std::nullopt, QStringLiteral("%1: urdfdom could not read all of it: %2")
                                  .arg(fileLabel, handler.errors.join(QStringLiteral("; ")))};
    UrdfDescription d = toDescription(*model, fileLabel);
    if (const QString bad = unprintableName(d); !bad.isEmpty())
        return {std::nullopt, QStringLiteral("%1: %2").arg(fileLabel, bad)};
    return {std::move(d), QString()};
}

UrdfRead readUrdfFile(const QString& path)
{
    QByteArray text;
    if (const QString e = readWholeFile(path, text); !e.isEmpty())
        return {std::nullopt, e};
    return parseUrdf(text, path);
}

int UrdfDescription::linkIndex(const QString& linkName) const
{
    for (size_t i = 0; i < links.size(); ++i)
        if (links[i].name == linkName)
            return int(i);
    return -1;
}

int UrdfDescription::jointIndex(const QString& jointName) const
{
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == jointName)
            return int(i);
    return -1;
}

const char* urdfJointTypeName(UrdfJointType type)
{
    switch (type) {
    case UrdfJointType::Revolute: return "revolute";
    case UrdfJointType::Continuous: return "continuous";
    case UrdfJointType::Prismatic: return "prismatic";
    case UrdfJointType::Fixed: return "fixed";
    case UrdfJointType::Floating: return "floating";
    case UrdfJointType::Planar: return "planar";
    }
    return "fixed";
}

}  // namespace gs
