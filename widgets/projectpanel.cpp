#include "projectpanel.h"

#include "document.h"
#include "gait/gaitfields.h"
#include "ik/ikfields.h"
#include "kinematics/robotvalidation.h"
#include "pso/psofields.h"
#include "pso/psopresets.h"

#include <QComboBox>
#include <QScrollArea>
#include <QVBoxLayout>

namespace gs {

namespace {
PsoSettings& psoOf(Project& p) { return p.gait.ik.pso; }
IkSettings& ikOf(Project& p) { return p.gait.ik; }
GaitParameters& gaitOf(Project& p) { return p.gait; }

FieldErrors robotAndGait(const Project& p)
{
    FieldErrors e = prefixed(validate(p.robot), QStringLiteral("robot"));
    if (e.empty())
        e = p.gait.validateFor(p.robot);
    return e;
}
}  // namespace

ProjectPanel::ProjectPanel(Document* doc, Check check, QWidget* parent)
    : QWidget(parent)
    , m_doc(doc)
    , m_form(new FieldForm)
    , m_check(std::move(check))
{
    auto* box = new QVBoxLayout(this);
    box->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(m_form);
    box->addWidget(scroll);
    connect(m_form, &FieldForm::edited, this, &ProjectPanel::apply);
    connect(doc, &Document::projectChanged, this, &ProjectPanel::refresh);
}

void ProjectPanel::addField(const FieldInfo& info, const QString& path, Getter get, Setter set)
{
    const int i = m_form->addField(info, path);
    m_access.emplace_back(std::move(get), std::move(set));
    m_form->setValue(i, m_access.back().first(m_doc->project()));
}

void ProjectPanel::refresh()
{
    for (size_t i = 0; i < m_access.size(); ++i)
        m_form->setValue(int(i), m_access[i].first(m_doc->project()));
}

void ProjectPanel::apply(int index, double v)
{
    Project p = m_doc->project();
    m_access[size_t(index)].second(p, v);
    if (const FieldErrors e = m_check(p); !e.empty()) {  // the core's own rules: refused, the old value stays
        m_form->showMessage(formatErrors(e));
        m_form->setValue(index, m_access[size_t(index)].first(m_doc->project()));
        return;
    }
    const QString& path = m_form->path(index);
    m_doc->editProject(p, tr("Set %1").arg(path), path);
}

namespace {
/// The paper's IK-PSO has no refinement and GaitSwarm's default has it: in this panel, whose settings drive the IK,
/// those two presets mean the whole method, refinement included. (A preset in a file or on the command line sets
/// only the swarm.) Nothing for the other presets.
std::optional<bool> refinementOfPreset(const QString& name)
{
    if (name == QLatin1String("paper"))
        return false;
    if (name == QLatin1String("gaitswarm"))
        return true;
    return std::nullopt;
}
}  // namespace

PsoPanel::PsoPanel(Document* doc, QWidget* parent)
    : ProjectPanel(
          doc, [](const Project& p) { return p.gait.ik.validate(); }, parent)
    , m_presets(new QComboBox)
{
    m_presets->addItem(tr("Apply a preset…"));
    for (const PsoPresetInfo& i : psoPresets()) {
        const QString label = i.name == QLatin1String("gaitswarm") ? tr("GaitSwarm default") : i.name;
        m_presets->addItem(label, i.name);
        QString tip = i.description;
        if (const std::optional<bool> refine = refinementOfPreset(i.name))
            tip +=
                *refine ? tr(" Turns the refinement on.") : tr(" Turns the refinement off: the paper's swarm alone.");
        m_presets->setItemData(m_presets->count() - 1, tip, Qt::ToolTipRole);
    }
    m_presets->setObjectName(QStringLiteral("presets"));
    static_cast<QVBoxLayout*>(layout())->insertWidget(0, m_presets);
    connect(m_presets, &QComboBox::activated, this, [this](int i) {
        if (i > 0)
            applyPreset(m_presets->itemData(i).toString());
        m_presets->setCurrentIndex(0);
    });
    addTable(psoFields(), QStringLiteral("pso"), &psoOf);
    addTable(ikFields(), QStringLiteral("pso"), &ikOf);
}

bool PsoPanel::applyPreset(const QString& name)
{
    Project p = m_doc->project();
    const std::optional<PsoSettings> s = withPsoPreset(name, p.gait.ik.pso);
    if (!s)
        return false;
    p.gait.ik.pso = *s;
    if (const std::optional<bool> refine = refinementOfPreset(name))
        p.gait.ik.refine = *refine;
    m_doc->editProject(p, tr("Apply preset %1").arg(name));
    return true;
}

ProjectPanel* makeGaitPanel(Document* doc, QWidget* parent)
{
    auto* panel = new ProjectPanel(
        doc, [](const Project& p) { return p.gait.validateFor(p.robot); }, parent);
    panel->addTable(gaitFields(), QStringLiteral("gait"), &gaitOf);
    return panel;
}

ProjectPanel* makeRobotPanel(Document* doc, QWidget* parent)
{
    auto* panel = new ProjectPanel(doc, &robotAndGait, parent);
    const auto add = [&](RobotNumber kind, const char* path, double (*get)(const BipedDescription&),
                         void (*set)(BipedDescription&, double)) {
        FieldInfo info = robotNumber(kind);
        info.key = path;
        panel->addField(
            info, QStringLiteral("robot.%1").arg(QLatin1String(path)),
            [get, s = info.scale](const Project& p) { return get(p.robot.biped) / s; },
            [set, s = info.scale](Project& p, double v) { set(p.robot.biped, v * s); });
    };
    using B = BipedDescription;
    add(
        RobotNumber::Length, "torso.length", [](const B& b) { return b.torso.length; },
        [](B& b, double v) { b.torso.length = v; });
    add(
        RobotNumber::Mass, "torso.mass", [](const B& b) { return b.torso.mass; },
        [](B& b, double v) { b.torso.mass = v; });
    add(
        RobotNumber::Offset, "torso.com", [](const B& b) { return b.torso.comOffset; },
        [](B& b, double v) { b.torso.comOffset = v; });
    add(
        RobotNumber::Length, "thigh.length", [](const B& b) { return b.thigh.length; },
        [](B& b, double v) { b.thigh.length = v; });
    add(
        RobotNumber::Mass, "thigh.mass", [](const B& b) { return b.thigh.mass; },
        [](B& b, double v) { b.thigh.mass = v; });
    add(
        RobotNumber::Offset, "thigh.com", [](const B& b) { return b.thigh.comOffset; },
        [](B& b, double v) { b.thigh.comOffset = v; });
    add(
        RobotNumber::Length, "shank.length", [](const B& b) { return b.shank.length; },
        [](B& b, double v) { b.shank.length = v; });
    add(
        RobotNumber::Mass, "shank.mass", [](const B& b) { return b.shank.mass; },
        [](B& b, double v) { b.shank.mass = v; });
    add(
        RobotNumber::Offset, "shank.com", [](const B& b) { return b.shank.comOffset; },
        [](B& b, double v) { b.shank.comOffset = v; });
    add(
        RobotNumber::Length, "foot.ankle_height", [](const B& b) { return b.foot.ankleHeight; },
        [](B& b, double v) { b.foot.ankleHeight = v; });
    add(
        RobotNumber::Sole, "foot.heel", [](const B& b) { return b.foot.heel; },
        [](B& b, double v) { b.foot.heel = v; });
    add(
        RobotNumber::Sole, "foot.toe", [](const B& b) { return b.foot.toe; }, [](B& b, double v) { b.foot.toe = v; });
    add(
        RobotNumber::Mass, "foot.mass", [](const B& b) { return b.foot.mass; },
        [](B& b, double v) { b.foot.mass = v; });
    return panel;
}

}  // namespace gs
