#include "gait/gaitparameters.h"

#include "gait/gaitfields.h"
#include "gait/swingoffset.h"
#include "kinematics/bipedmodel.h"
#include "kinematics/modelfactory.h"

#include <QLocale>

#include <algorithm>
#include <cmath>

namespace gs {

namespace {

QString keyframePath(size_t i, const char* field)
{
    return QStringLiteral("gait.keyframes[%1].%2").arg(i).arg(QLatin1String(field));
}

/// The rules between keyframes and against the walk, for keyframes whose own fields are valid in a walk whose
/// scalar fields are, in order: step in the walk, distinct phases, the sole over the ground. The first rule broken
/// stops the later ones; each keyframe is named at most once a rule.
/// The keyframes' indices by the steps they shape, each sorted by phase: every step's; each step's own; and, for a
/// step with keyframes of its own, those with every step's.
struct KeyframeSets {
    std::vector<size_t> every;
    std::vector<std::vector<size_t>> own, merged;
};

KeyframeSets keyframeSets(const GaitParameters& g)
{
    const std::vector<SwingKeyframe>& ks = g.keyframes;
    const auto byPhase = [&](size_t a, size_t b) {
        return ks[a].phase < ks[b].phase || (ks[a].phase == ks[b].phase && a < b);
    };
    KeyframeSets s;
    s.own.resize(size_t(g.steps));
    for (size_t i = 0; i < ks.size(); ++i)
        (ks[i].step == SwingKeyframe::kEveryStep ? s.every : s.own[size_t(ks[i].step - 1)]).push_back(i);
    std::sort(s.every.begin(), s.every.end(), byPhase);
    s.merged.resize(s.own.size());
    for (size_t k = 0; k < s.own.size(); ++k) {
        if (s.own[k].empty())
            continue;
        s.merged[k] = s.every;
        s.merged[k].insert(s.merged[k].end(), s.own[k].begin(), s.own[k].end());
        std::sort(s.merged[k].begin(), s.merged[k].end(), byPhase);
    }
    return s;
}

/// Two keyframes too close on one step: named at the later of the two in the file, once.
FieldErrors keyframeGaps(const std::vector<SwingKeyframe>& ks, const KeyframeSets& sets)
{
    FieldErrors e;
    std::vector<bool> reported(ks.size(), false);
    const auto checkGaps = [&](const std::vector<size_t>& set) {
        for (size_t n = 1; n < set.size(); ++n) {
            const size_t a = std::min(set[n - 1], set[n]), b = std::max(set[n - 1], set[n]);
            if (ks[set[n]].phase - ks[set[n - 1]].phase >= SwingKeyframe::kMinPhaseGap || reported[b])
                continue;
            reported[b] = true;
            const int step = std::max(ks[a].step, ks[b].step);  // a step's own, or 0 when both are every step's
            const QString shared =
                step == SwingKeyframe::kEveryStep ? QStringLiteral("every step") : QStringLiteral("step %1").arg(step);
            e.push_back({keyframePath(b, "phase"), formatValue(ks[b].phase),
                         QStringLiteral("within %1 of gait.keyframes[%2] (phase %3), and both shape %4: two "
                                        "waypoints of one step need distinct phases")
                             .arg(formatValue(SwingKeyframe::kMinPhaseGap))
                             .arg(a)
                             .arg(formatValue(ks[a].phase))
                             .arg(shared)});
        }
    };
    checkGaps(sets.every);
    for (size_t k = 0; k < sets.own.size(); ++k)
        if (!sets.own[k].empty())
            checkGaps(sets.merged[k]);
    return e;
}

/// The swing sole over the ground: each distinct set of keyframes once, blamed on its keyframe nearest the lowest
/// point.
FieldErrors keyframeGround(const GaitParameters& g, const KeyframeSets& sets)
{
    const std::vector<SwingKeyframe>& ks = g.keyframes;
    const std::vector<size_t>& every = sets.every;
    const std::vector<std::vector<size_t>>&own = sets.own, &merged = sets.merged;
    FieldErrors e;
    std::vector<bool> blamedBefore(ks.size(), false);
    const auto checkGround = [&](const std::vector<size_t>& set, int step) {
        std::vector<SwingKeyframe> frames;
        for (const size_t i : set)
            frames.push_back(ks[i]);
        const SwingOffset::Lowest low = SwingOffset(frames).lowestSole(g.liftHeight, g.apexPhase);
        if (low.y >= -SwingKeyframe::kGroundTolerance)
            return;
        const size_t blamed = *std::min_element(set.begin(), set.end(), [&](size_t a, size_t b) {
            return std::abs(ks[a].phase - low.phase) < std::abs(ks[b].phase - low.phase);
        });
        if (blamedBefore[blamed])  // a keyframe for every step, under the ground on another step already
            return;
        blamedBefore[blamed] = true;
        e.push_back({keyframePath(blamed, "up_m"), formatValue(ks[blamed].up),
                     QStringLiteral("puts the swing sole %1 m under the ground at phase %2 of step %3: the plan's "
                                    "swing height plus the keyframes' offsets must stay >= 0")
                         .arg(QString::number(-low.y, 'g', 3), QString::number(low.phase, 'f', 3))
                         .arg(step)});
    };
    if (!every.empty()) {
        const auto plain = std::find_if(own.begin(), own.end(), [](const auto& o) { return o.empty(); });
        if (plain != own.end())
            checkGround(every, int(plain - own.begin()) + 1);
    }
    for (size_t k = 0; k < own.size(); ++k)
        if (!own[k].empty())
            checkGround(merged[k], int(k) + 1);
    return e;
}

FieldErrors keyframeRules(const GaitParameters& g)
{
    const std::vector<SwingKeyframe>& ks = g.keyframes;
    FieldErrors e;
    for (size_t i = 0; i < ks.size(); ++i)
        if (ks[i].step > g.steps)
            e.push_back(
                {keyframePath(i, "step"), formatValue(ks[i].step),
                 QStringLiteral("must lie in [0, %1]: the walk has %1 steps (0 shapes every step)").arg(g.steps)});
    if (!e.empty())
        return e;
    const KeyframeSets sets = keyframeSets(g);
    if (FieldErrors gaps = keyframeGaps(ks, sets); !gaps.empty())
        return gaps;
    return keyframeGround(g, sets);
}

}  // namespace

FieldErrors GaitParameters::validate() const
{
    FieldErrors e = validateFields(gaitFields(), *this, QStringLiteral("gait"));
    for (size_t i = 0; i < keyframes.size(); ++i) {
        const FieldErrors k =
            validateFields(swingKeyframeFields(), keyframes[i], QStringLiteral("gait.keyframes[%1]").arg(i));
        e.insert(e.end(), k.begin(), k.end());
    }
    if (e.empty()) {  // the scalar fields and every keyframe's own fields are valid
        const FieldErrors rules = keyframeRules(*this);
        e.insert(e.end(), rules.begin(), rules.end());
    }
    const FieldErrors ikErrors = ik.validate();
    e.insert(e.end(), ikErrors.begin(), ikErrors.end());
    return e;
}

FieldErrors GaitParameters::validateFor(const RobotDescription& robot) const
{
    if (FieldErrors e = validate(); !e.empty())
        return e;
    if (robot.type != RobotType::Biped)
        return {{QStringLiteral("robot.type"), QStringLiteral("\"chain\""),
                 QStringLiteral("gaits need a biped (robot %1)").arg(formatText(robot.name))}};
    const auto model = makeModel(robot);
    if (!(model->totalMass() > 1e-9))
        return {{QStringLiteral("robot.mass"), formatValue(model->totalMass()),
                 QStringLiteral("a gait follows the centre of mass, so the robot needs mass (robot %1)")
                     .arg(formatText(robot.name))}};
    const auto standing = model->pose(Eigen::VectorXd::Zero(BipedModel::kDof)).com().y();
    if (comHeight >= standing)
        return {{QStringLiteral("gait.com_height"), formatValue(comHeight),
                 QStringLiteral("must be below the robot's standing COM height (%1 m), the most the legs can reach")
                     .arg(standing, 0, 'g', 6)}};
    return {};
}

}  // namespace gs
