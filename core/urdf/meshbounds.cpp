#include "urdf/meshbounds.h"

#include "io/fileio.h"

#include <QDir>
#include <QFileInfo>
#include <QList>

#include <cmath>
#include <cstring>

namespace gs {

namespace {

constexpr qint64 kMaxMeshBytes = qint64(64) << 20;

/// Adds one vertex; false when it is not finite.
bool extend(Eigen::AlignedBox3d& box, const Eigen::Vector3d& v)
{
    if (!v.allFinite())
        return false;
    box.extend(v);
    return true;
}

/// Binary STL: 80-byte header, uint32 triangle count, then 50 bytes a triangle (normal, three vertices as
/// little-endian float32, a uint16). Recognised by its exact size, since ASCII files and some binary ones both
/// start with "solid".
std::optional<Eigen::AlignedBox3d> binaryStl(const QByteArray& data, QString* problem)
{
    quint32 count = 0;
    std::memcpy(&count, data.constData() + 80, 4);
    Eigen::AlignedBox3d box;
    for (quint32 t = 0; t < count; ++t) {
        const char* tri = data.constData() + 84 + 50 * qint64(t) + 12;
        for (int v = 0; v < 3; ++v) {
            float xyz[3];
            std::memcpy(xyz, tri + 12 * v, 12);
            if (!extend(box, Eigen::Vector3d(xyz[0], xyz[1], xyz[2]))) {
                *problem = QStringLiteral("triangle %1 has a vertex that is not a finite number").arg(t);
                return std::nullopt;
            }
        }
    }
    if (box.isEmpty()) {
        *problem = QStringLiteral("no triangle");
        return std::nullopt;
    }
    return box;
}

/// ASCII STL ("vertex x y z") or OBJ ("v x y z"): every line that starts with `keyword`.
std::optional<Eigen::AlignedBox3d> textVertices(const QByteArray& data, const QByteArray& keyword, QString* problem)
{
    Eigen::AlignedBox3d box;
    int lineNumber = 0;
    for (const QByteArray& raw : data.split('\n')) {
        ++lineNumber;
        const QList<QByteArray> words = raw.simplified().split(' ');
        if (words.isEmpty() || words.front() != keyword)
            continue;
        bool ok = words.size() >= 4;
        Eigen::Vector3d v;
        for (int i = 0; ok && i < 3; ++i)
            v[i] = words[i + 1].toDouble(&ok);
        if (!ok || !extend(box, v)) {
            *problem = QStringLiteral("line %1: \"%2\" is not a vertex of three finite numbers")
                           .arg(lineNumber)
                           .arg(QString::fromUtf8(raw.simplified().left(60)));
            return std::nullopt;
        }
    }
    if (box.isEmpty()) {
        *problem = QStringLiteral("no vertex");
        return std::nullopt;
    }
    return box;
}

}  // namespace

std::optional<Eigen::AlignedBox3d> meshBox(const QByteArray& data, const QString& suffix, QString* problem)
{
    if (suffix == QLatin1String("obj"))
        return textVertices(data, "v", problem);
    if (suffix != QLatin1String("stl")) {
        *problem = QStringLiteral("the import bounds STL and OBJ meshes only, not .%1").arg(suffix);
        return std::nullopt;
    }
    if (data.size() >= 84) {
        quint32 count = 0;
        std::memcpy(&count, data.constData() + 80, 4);
        if (data.size() == 84 + 50 * qint64(count))
            return binaryStl(data, problem);
    }
    return textVertices(data, "vertex", problem);
}

QStringList meshCandidates(const QString& filename, const QString& urdfDir, const QStringList& packagePaths)
{
    static const QLatin1String package("package://"), file("file://");
    if (filename.startsWith(file))
        return {filename.mid(file.size())};
    if (!filename.startsWith(package))
        return {QFileInfo(filename).isAbsolute() ? filename : QDir(urdfDir).filePath(filename)};
    const QString rest = filename.mid(package.size());
    const qsizetype slash = rest.indexOf(u'/');
    const QString afterPackage = slash < 0 ? rest : rest.mid(slash + 1);
    QStringList dirs = packagePaths;
    dirs << urdfDir << QDir(urdfDir).filePath(QStringLiteral(".."));
    QStringList out;
    for (const QString& dir : dirs)
        out << QDir::cleanPath(QDir(dir).filePath(rest)) << QDir::cleanPath(QDir(dir).filePath(afterPackage));
    out.removeDuplicates();
    return out;
}

namespace {

/// The files, in the candidates' folders, named as a candidate ignoring case.
QStringList caseInsensitiveMatches(const QStringList& candidates)
{
    QStringList out;
    for (const QString& c : candidates) {
        const QFileInfo want(c);
        const QDir dir = want.dir();
        if (!dir.exists())
            continue;
        for (const QString& name : dir.entryList(QDir::Files))
            if (name.compare(want.fileName(), Qt::CaseInsensitive) == 0)
                out << QDir::cleanPath(dir.filePath(name));
    }
    out.removeDuplicates();
    return out;
}

}  // namespace

MeshBounds boundMesh(const QString& filename, const QString& urdfDir, const QStringList& packagePaths)
{
    MeshBounds out;
    const QStringList candidates = meshCandidates(filename, urdfDir, packagePaths);
    for (const QString& c : candidates)
        if (QFileInfo(c).isFile()) {
            out.path = c;
            break;
        }
    if (out.path.isEmpty()) {
        const QStringList other = caseInsensitiveMatches(candidates);
        if (other.size() != 1) {
            out.problem = QStringLiteral("mesh \"%1\" not found (tried %2)%3")
                              .arg(filename, candidates.join(QStringLiteral(", ")),
                                   other.isEmpty() ? QString()
                                                   : QStringLiteral("; %1 files match it ignoring case: %2")
                                                         .arg(other.size())
                                                         .arg(other.join(QStringLiteral(", "))));
            return out;
        }
        out.path = other.front();
        out.note = QStringLiteral("mesh \"%1\" not found as spelt; %2 (the name's case differs) used: the only file "
                                  "that matches it ignoring case; correct the URDF's name or the file's")
                       .arg(filename, out.path);
    }
    QByteArray data;
    if (const QString e = readWholeFile(out.path, data, kMaxMeshBytes); !e.isEmpty()) {
        out.problem = e;
        return out;
    }
    QString why;
    out.box = meshBox(data, QFileInfo(out.path).suffix().toLower(), &why);
    if (!out.box)
        out.problem = QStringLiteral("%1: %2").arg(out.path, why);
    return out;
}

}  // namespace gs
