#pragma once
// Reads a URDF file with urdfdom (Debian's liburdfdom) into a plain UrdfDescription. urdfdom's types stay in
// urdfreader.cpp: nothing after the reader sees them.

#include "urdf/urdfdescription.h"

#include <QString>

#include <optional>

namespace gs {

struct UrdfRead {
    std::optional<UrdfDescription> robot;
    QString error;  ///< "file: reason" when robot is empty
};

/// Reads `path`. Refuses a xacro file (a xacro: element, or a ${...} or $(...) expression in an attribute; never text
/// in a comment) with how to expand it, and a file urdfdom cannot parse with urdfdom's own message (which names the
/// line for malformed XML).
UrdfRead readUrdfFile(const QString& path);
/// The same for URDF text; `fileLabel` names it in messages and becomes UrdfDescription::file.
UrdfRead parseUrdf(const QByteArray& text, const QString& fileLabel);

}  // namespace gs
