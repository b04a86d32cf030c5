#include "cli/fieldscommand.h"

#include "cli/clioptions.h"
#include "gait/gaitfields.h"
#include "ik/ikfields.h"
#include "io/projectfile.h"
#include "kinematics/robotvalidation.h"
#include "pso/psofields.h"
#include "sim/simverdict.h"
#include "terminal/terminal.h"

#include <QTextStream>

namespace gs::cli {

namespace {

QString typeName(const FieldInfo& f)
{
    switch (f.type) {
    case FieldType::Real: return QStringLiteral("number");
    case FieldType::Integer: return QStringLiteral("integer");
    case FieldType::Boolean: return QStringLiteral("boolean");
    case FieldType::Choice: return QStringLiteral("string");
    }
    return QString();
}

struct Row {
    QString key, type, unit, defaultText, allowed, meaning;
};

template <typename S>
void addRows(QList<Row>& rows, FieldTable<S> table, const S& defaults)
{
    for (const Field<S>& f : table)
        rows.push_back({QLatin1String(f.info.key), typeName(f.info), QLatin1String(f.info.unit),
                        f.info.valueText(f.fileValue(defaults)), f.info.rangeText(),
                        QLatin1String(f.info.description)});
}

void print(QTextStream& o, const QString& title, const QList<Row>& rows, bool markdown, bool withDefault)
{
    if (markdown) {
        o << "<!-- fields:" << title << " -->\n";
        o << (withDefault ? "| Field | Type | Unit | Default | Allowed | Meaning |\n|---|---|---|---|---|---|\n"
                          : "| Number | Type | Unit | Allowed | Meaning |\n|---|---|---|---|---|\n");
        for (const Row& r : rows) {
            o << "| `" << r.key << "` | " << r.type << " | " << r.unit << " | ";
            if (withDefault)
                o << r.defaultText << " | ";
            o << r.allowed << " | " << r.meaning << " |\n";
        }
        o << "<!-- /fields:" << title << " -->\n\n";
        return;
    }
    o << title << '\n';
    for (const Row& r : rows)
        o << QStringLiteral("  %1 %2 %3 %4  %5\n")
                 .arg(r.key, -24)
                 .arg(r.type, -8)
                 .arg(withDefault ? QStringLiteral("default %1").arg(r.defaultText) : QString(), -24)
                 .arg(r.allowed + (r.unit.isEmpty() || r.type == QLatin1String("string") ? QString() : u' ' + r.unit),
                      -28)
                 .arg(r.meaning);
    o << '\n';
}

}  // namespace

int runFields(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "List every field of the project and gait files' \"gait\" and \"pso\" sections (with the built-in project's "
        "defaults), the kinds of number a robot file holds, and the simulation's settings and verdict limits "
        "(`simulate`'s options): type, default, allowed range, unit, meaning."));
    p.addPositionalArgument(QStringLiteral("fields"), QStringLiteral("The command."));
    p.addOption({QStringLiteral("markdown"), QStringLiteral("Print Markdown tables (the docs' field tables).")});
    if (!parseArguments(p, arguments))
        return ExitConverged;
    rejectExtraArguments(p);
    const bool md = p.isSet(QStringLiteral("markdown"));
    const Project project = defaultProject();
    QTextStream o(terminal(stdout));
    QList<Row> gait, pso, robot, sim, verdict;
    addRows(gait, gaitFields(), project.gait);
    addRows(pso, psoFields(), project.gait.ik.pso);
    addRows(pso, ikFields(), project.gait.ik);
    addRows(sim, simFields(), SimSettings());
    addRows(verdict, simVerdictFields(), SimSettings().verdict);
    for (const FieldInfo& f : robotNumbers())
        robot.push_back({QLatin1String(f.key), typeName(f), QLatin1String(f.unit), QString(), f.rangeText(),
                         QLatin1String(f.description)});
    print(o, QStringLiteral("gait"), gait, md, true);
    print(o, QStringLiteral("pso"), pso, md, true);
    print(o, QStringLiteral("robot"), robot, md, false);
    print(o, QStringLiteral("sim"), sim, md, true);
    print(o, QStringLiteral("sim.verdict"), verdict, md, true);
    return ExitConverged;
}

}  // namespace gs::cli
