#pragma once
// The bounding box of a foot's mesh, read without a mesh library: STL (ASCII or binary) and Wavefront OBJ vertices.
// Other formats (COLLADA .dae, ...) are not read; the import then says so and falls back to the link's frame.

#include <Eigen/Geometry>
#include <QString>
#include <QStringList>

#include <optional>

namespace gs {

struct MeshBounds {
    std::optional<Eigen::AlignedBox3d> box;  ///< m, in the mesh's own frame, before the URDF's scale
    QString path;                            ///< the file found (empty when none was)
    QString problem;                         ///< why there is no box: not found (with the places tried), unread
    QString note;  ///< a warning when the file was found by a name whose case differs from the URDF's
};

/// Where a URDF mesh filename points: `package://PKG/REST` is tried as DIR/PKG/REST and DIR/REST for each DIR of
/// `packagePaths`, then the URDF's folder and its parent; `file://ABS` is ABS; a relative name is relative to the
/// URDF's folder. Returns the candidates in that order.
QStringList meshCandidates(const QString& filename, const QString& urdfDir, const QStringList& packagePaths);

/// Finds and bounds the mesh. When no candidate exists as spelt and exactly one file in the candidates' folders has
/// the name ignoring case (repositories ship `foot.stl` for a URDF's `foot.STL`), that file is used and `note` says so.
/// Files larger than 64 MiB, empty meshes and non-finite vertices are refused.
MeshBounds boundMesh(const QString& filename, const QString& urdfDir, const QStringList& packagePaths);

/// The bounding box of mesh bytes: `suffix` is "stl" or "obj" (lower case). Empty when the bytes hold no vertex or
/// a non-finite one (`problem` says which).
std::optional<Eigen::AlignedBox3d> meshBox(const QByteArray& data, const QString& suffix, QString* problem);

}  // namespace gs
