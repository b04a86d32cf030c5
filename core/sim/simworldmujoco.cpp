// SimWorld over MuJoCo 2.2 (simworld.h): the planar world as a sagittal ("boom") model, or with free roots as the
// free world. The plane's (x, y) are the model's (x, z); a body's angle turns it about the model's -y axis, so a
// counter-clockwise turn in the plane stays counter-clockwise. Nothing of MuJoCo leaves this file.

#include "sim/simworldengine.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <locale>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gs {

namespace {

/// m: half the lateral width of every box (the plane has no width; MuJoCo's boxes need one). It spreads a box's
/// contact over two rows of points and changes nothing in the plane.
constexpr double kHalfWidth = 0.02;
/// Contacts: a critically damped spring of this time constant (s), MuJoCo's default impedance.
constexpr double kContactTimeConstant = 0.002;
constexpr int kMaxContacts = 40;

/// MuJoCo's error handler exits the process by default: ours throws (the engine is built with unwind tables), and
/// its warnings are kept for the world that raised them instead of written to MUJOCO_LOG.TXT.
thread_local std::string t_warning;
void installHandlers()
{
    static std::once_flag once;
    std::call_once(once, [] {
        mju_user_error = [](const char* msg) { throw std::runtime_error(std::string("MuJoCo: ") + msg); };
        mju_user_warning = [](const char* msg) { t_warning = msg; };
    });
}

/// MuJoCo's XML parser keeps global state (the last model): one load at a time.
std::mutex& loadMutex()
{
    static std::mutex m;
    return m;
}

struct Body {
    SimWorld::BodySpec spec;
    int parentJoint = -1;  ///< the revolute joint that holds it to its parent, -1: a planar root
    int id = -1;           ///< MuJoCo's body id
    int hingeAdr = -1;     ///< qpos address of the hinge that turns it (its joint's, or its root's)
};
struct Box {
    int body = -1;
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0, friction = 0;
};
struct Joint {
    int a = -1, b = -1;
    Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
    double angleNow = 0, lower = 0, upper = 0;
    bool limit = false;
    int qpos = -1, dof = -1;
    bool motor = false;
    double speed = 0, maxTorque = 0, damping = 0;  ///< the motor's target, bound and damping this step (setMotor)
    /// This step's motor gives its bound outright (maxTorque toward `speed`): the damper would have passed it.
    bool atBound = false;
    double boundTorque = 0;  ///< N m, signed, while atBound
};

/// A model element's name: `prefix` and a number ("b3", "ra0").
std::string name(const char* prefix, size_t i)
{
    std::string s(prefix);
    s += std::to_string(i);
    return s;
}

/// The 2D rotation by `a` (the plane's angle) applied to v.
Eigen::Vector2d rot(double a, const Eigen::Vector2d& v) { return Eigen::Rotation2Dd(a) * v; }

class MujocoEngine final : public SimWorld::Engine {
public:
    MujocoEngine(double gravity, double timeStep, bool free)
        : m_free(free)
        , m_gravity(gravity)
        , m_dt(timeStep)
    {
        installHandlers();
    }
    ~MujocoEngine() override
    {
        if (m_data)
            mj_deleteData(m_data);
        if (m_model)
            mj_deleteModel(m_model);
    }

    void addGround(double, double, double friction) override { m_groundFriction = friction; }
    int addBody(const SimWorld::BodySpec& spec) override
    {
        if (!SimWorld::representable(spec, SimEngine::MuJoCo, 1.0))
            throw std::invalid_argument("SimWorld::addBody: mass and inertia must be finite and > 1e-15");
        m_bodies.push_back({spec});
        return int(m_bodies.size()) - 1;
    }
    int addBox(int body, double x0, double x1, double y0, double y1, double friction) override
    {
        m_boxes.push_back({body, x0, x1, y0, y1, friction});
        return int(m_boxes.size()) - 1;
    }
    int addRevolute(int bodyA, int bodyB, const Eigen::Vector2d& anchor, double angleNow, double lower, double upper,
                    bool limit) override
    {
        if (m_bodies.at(size_t(bodyB)).parentJoint >= 0)
            throw std::logic_error("SimWorld::addRevolute: MuJoCo's bodies form a tree, one parent each");
        m_joints.push_back({bodyA, bodyB, anchor, angleNow, lower, upper, limit});
        m_bodies[size_t(bodyB)].parentJoint = int(m_joints.size()) - 1;
        return int(m_joints.size()) - 1;
    }
    void setMotor(int joint, double speed, double maxTorque, double damping) override
    {
        Joint& j = m_joints[size_t(joint)];
        ready();
        // "Reach `speed` with at most maxTorque" as the servo's damper c (speed - w_end), solved implicitly, c its D
        // (or maxTorque / |speed - w| at the step's start, which is D while the servo is not at its stall torque):
        // stable at any step, never past `speed`. step() bounds it by maxTorque.
        const double gap = speed - m_data->qvel[j.dof];
        j.motor = true;
        j.speed = speed;
        j.maxTorque = maxTorque;
        j.damping = damping > 0.0 ? damping : gap != 0.0 ? maxTorque / std::abs(gap) : 0.0;
        j.boundTorque = gap > 0.0 ? maxTorque : gap < 0.0 ? -maxTorque : 0.0;
    }
    double jointAngle(int joint) override
    {
        ready();
        return m_data->qpos[m_joints[size_t(joint)].qpos];
    }
    double jointSpeed(int joint) override
    {
        ready();
        return m_data->qvel[m_joints[size_t(joint)].dof];
    }
    double motorTorque(int joint) override
    {
        ready();
        const Joint& j = m_joints[size_t(joint)];
        if (!j.motor)
            return 0.0;
        return j.atBound ? j.boundTorque : j.damping * (j.speed - m_data->qvel[j.dof]);
    }
    void step() override;
    void findContacts() override
    {
        ready();
        mj_forward(m_model, m_data);
    }
    Eigen::Vector2d position(int body) override
    {
        const int id = ready(body);
        const mjtNum* p = m_data->xpos + 3 * id;
        return {p[0], p[2]};
    }
    double angle(int body) override;
    Eigen::Vector2d centreOfMass(int body) override
    {
        const int id = ready(body);
        const mjtNum* p = m_data->xipos + 3 * id;
        return {p[0], p[2]};
    }
    Eigen::Vector2d velocity(int body) override
    {
        mjtNum v[6];
        mj_objectVelocity(m_model, m_data, mjOBJ_BODY, ready(body), v, 0);
        return {v[3], v[5]};
    }
    double angularVelocity(int body) override
    {
        mjtNum v[6];
        mj_objectVelocity(m_model, m_data, mjOBJ_BODY, ready(body), v, 0);
        return -v[1];  // about -y
    }
    Eigen::Vector2d worldPoint(int body, const Eigen::Vector2d& local) override
    {
        const int id = ready(body);
        const mjtNum* p = m_data->xpos + 3 * id;
        const mjtNum* r = m_data->xmat + 9 * id;  // row-major: world = R local
        return {p[0] + r[0] * local.x() + r[2] * local.y(), p[2] + r[6] * local.x() + r[8] * local.y()};
    }
    Eigen::Vector2d localPoint(int body, const Eigen::Vector2d& world) override
    {
        const int id = ready(body);
        const mjtNum* p = m_data->xpos + 3 * id;
        const mjtNum* r = m_data->xmat + 9 * id;
        const double dx = world.x() - p[0], dz = world.y() - p[2];
        return {r[0] * dx + r[6] * dz, r[2] * dx + r[8] * dz};
    }
    void applyForce(int body, const Eigen::Vector2d& force, const Eigen::Vector2d& point) override
    {
        const int id = ready(body);
        mjtNum* f = m_data->xfrc_applied + 6 * id;  // force and torque at the body's centre of mass
        const mjtNum* c = m_data->xipos + 3 * id;
        const double rx = point.x() - c[0], rz = point.y() - c[2];
        f[0] += force.x();
        f[2] += force.y();
        f[4] += rz * force.x() - rx * force.y();
    }
    int groundContacts(std::span<SimWorld::Contact> out) override;
    QString warning() const override { return m_warning; }
    double lateral(int body) override
    {
        const int id = ready(body);
        return m_data->xpos[3 * id + 1];
    }
    double roll(int body) override
    {
        const int id = ready(body);
        const mjtNum* r = m_data->xmat + 9 * id;  // the frame's y axis: (r[1], r[4], r[7])
        return std::atan2(r[7], r[4]);
    }

private:
    void ready()
    {
        if (!m_model)
            build();
    }
    int ready(int body)
    {
        ready();
        return m_bodies.at(size_t(body)).id;
    }
    void build();
    std::string xml() const;
    void writeBody(std::ostringstream& o, int b) const;
    void refresh()
    {
        mj_kinematics(m_model, m_data);
        mj_comPos(m_model, m_data);
        mj_comVel(m_model, m_data);
    }
    void noteWarnings();

    bool m_free;  ///< the free world: a free joint at each root instead of the planar one
    double m_gravity, m_dt, m_groundFriction = 0.8;
    std::vector<Body> m_bodies;
    std::vector<Box> m_boxes;
    std::vector<Joint> m_joints;
    std::vector<mjtNum> m_saved;   ///< qpos, qvel and the solver's warm start at the step's start
    std::vector<mjtNum> m_M0;      ///< each dof's compiled diagonal inertia, no armature (we add none)
    std::vector<int> m_boxOfGeom;  ///< per MuJoCo geom, our box, -1 for the ground
    int m_groundGeom = -1;
    mjModel* m_model = nullptr;
    mjData* m_data = nullptr;
    QString m_warning;
};

void MujocoEngine::writeBody(std::ostringstream& o, int b) const
{
    const Body& body = m_bodies[size_t(b)];
    const SimWorld::BodySpec& s = body.spec;
    Eigen::Vector2d pos = s.position;
    double turn = s.angle, across = s.lateral;
    if (body.parentJoint >= 0 && m_joints[size_t(body.parentJoint)].a >= 0) {
        const SimWorld::BodySpec& p = m_bodies[size_t(m_joints[size_t(body.parentJoint)].a)].spec;
        pos = rot(-p.angle, s.position - p.position);
        turn = s.angle - p.angle;
        across = s.lateral - p.lateral;  // a turn about y leaves y alone
    }
    o << "<body name=\"b" << b << "\" pos=\"" << pos.x() << ' ' << across << ' ' << pos.y() << "\" axisangle=\"0 -1 0 "
      << turn << "\">\n";
    o << "<inertial pos=\"" << s.com.x() << " 0 " << s.com.y() << "\" mass=\"" << s.mass << "\" diaginertia=\""
      << s.inertia << ' ' << s.inertia << ' ' << s.inertia << "\"/>\n";
    if (body.parentJoint < 0 && m_free) {
        o << "<freejoint name=\"rf" << b << "\"/>\n";
    } else if (body.parentJoint < 0) {
        // The planar root: slides along the world's x and z (given in the body's frame), then the hinge.
        const Eigen::Vector2d ex = rot(-s.angle, {1.0, 0.0}), ez = rot(-s.angle, {0.0, 1.0});
        o << "<joint name=\"rx" << b << "\" type=\"slide\" axis=\"" << ex.x() << " 0 " << ex.y() << "\"/>\n";
        o << "<joint name=\"rz" << b << "\" type=\"slide\" axis=\"" << ez.x() << " 0 " << ez.y() << "\"/>\n";
        o << "<joint name=\"ra" << b << "\" type=\"hinge\" axis=\"0 -1 0\" pos=\"" << s.com.x() << " 0 " << s.com.y()
          << "\"/>\n";
    } else {
        const Joint& j = m_joints[size_t(body.parentJoint)];
        const Eigen::Vector2d at = rot(-s.angle, j.anchor - s.position);
        o << "<joint name=\"j" << body.parentJoint << "\" type=\"hinge\" axis=\"0 -1 0\" pos=\"" << at.x() << " 0 "
          << at.y() << "\" ref=\"" << j.angleNow << "\" limited=\"" << (j.limit ? "true" : "false") << '"';
        if (j.limit)
            o << " range=\"" << j.lower << ' ' << j.upper << '"';
        o << "/>\n";
    }
    for (size_t k = 0; k < m_boxes.size(); ++k) {
        const Box& x = m_boxes[k];
        if (x.body != b)
            continue;
        o << "<geom name=\"g" << k << "\" type=\"box\" pos=\"" << 0.5 * (x.x0 + x.x1) << " 0 " << 0.5 * (x.y0 + x.y1)
          << "\" size=\"" << 0.5 * (x.x1 - x.x0) << ' ' << kHalfWidth << ' ' << 0.5 * (x.y1 - x.y0) << "\" friction=\""
          << x.friction << " 0.005 0.0001\" contype=\"1\" conaffinity=\"0\"/>\n";
    }
    for (size_t c = 0; c < m_joints.size(); ++c)
        if (m_joints[c].a == b)
            writeBody(o, m_joints[c].b);
    o << "</body>\n";
}

std::string MujocoEngine::xml() const
{
    std::ostringstream o;
    o.imbue(std::locale::classic());
    o.precision(17);
    o << "<mujoco model=\"gaitswarm\">\n<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
    o << "<option timestep=\"" << m_dt << "\" gravity=\"0 0 " << -m_gravity
      << "\" integrator=\"Euler\" cone=\"elliptic\" impratio=\"10\"/>\n";
    o << "<size nconmax=\"" << kMaxContacts << "\" njmax=\"" << 4 * kMaxContacts << "\"/>\n";
    o << "<default><geom solref=\"" << kContactTimeConstant << " 1\" condim=\"3\"/></default>\n<worldbody>\n";
    o << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" friction=\"" << m_groundFriction
      << " 0.005 0.0001\" contype=\"0\" conaffinity=\"1\"/>\n";
    for (size_t b = 0; b < m_bodies.size(); ++b) {
        const int pj = m_bodies[b].parentJoint;
        if (pj < 0 || m_joints[size_t(pj)].a < 0)
            writeBody(o, int(b));
    }
    o << "</worldbody>\n</mujoco>\n";
    return o.str();
}

void MujocoEngine::build()
{
    const std::string text = xml();
    char error[1000] = "";
    {
        std::lock_guard lock(loadMutex());
        mjVFS* vfs = new mjVFS;  // 2 MB of file table: never on the stack
        mj_defaultVFS(vfs);
        if (mj_makeEmptyFileVFS(vfs, "gaitswarm.xml", int(text.size())) == 0) {
            std::memcpy(vfs->filedata[mj_findFileVFS(vfs, "gaitswarm.xml")], text.data(), text.size());
            m_model = mj_loadXML("gaitswarm.xml", vfs, error, int(sizeof error));
        }
        mj_deleteVFS(vfs);
        delete vfs;
    }
    if (!m_model)
        throw std::invalid_argument(std::string("SimWorld: MuJoCo refused the model: ") + error);
    m_data = mj_makeData(m_model);
    for (Body& b : m_bodies) {
        const int self = int(&b - m_bodies.data());
        b.id = mj_name2id(m_model, mjOBJ_BODY, name("b", size_t(self)).c_str());
        const std::string hinge = b.parentJoint < 0 ? name("ra", size_t(self)) : name("j", size_t(b.parentJoint));
        const int hingeId = mj_name2id(m_model, mjOBJ_JOINT, hinge.c_str());
        b.hingeAdr = hingeId >= 0 ? m_model->jnt_qposadr[hingeId] : -1;  // -1: a free root
    }
    for (Joint& j : m_joints) {
        const int id = mj_name2id(m_model, mjOBJ_JOINT, name("j", size_t(&j - m_joints.data())).c_str());
        j.qpos = m_model->jnt_qposadr[id];
        j.dof = m_model->jnt_dofadr[id];
    }
    m_M0.assign(m_model->dof_M0, m_model->dof_M0 + m_model->nv);
    m_groundGeom = mj_name2id(m_model, mjOBJ_GEOM, "ground");
    m_boxOfGeom.assign(size_t(m_model->ngeom), -1);
    for (size_t k = 0; k < m_boxes.size(); ++k)
        m_boxOfGeom[size_t(mj_name2id(m_model, mjOBJ_GEOM, name("g", k).c_str()))] = int(k);
    refresh();
}

double MujocoEngine::angle(int body)
{
    ready();
    // The body's angle as it was built plus what every hinge between it and the world has turned since (continuous,
    // as Box2D's, not wrapped).
    double a = 0.0;
    for (int b = body; b >= 0;) {
        const Body& x = m_bodies[size_t(b)];
        if (x.hingeAdr < 0) {  // a free root: its x axis's direction in the x-z plane
            const mjtNum* r = m_data->xmat + 9 * x.id;
            return a + std::atan2(r[6], r[0]);
        }
        a += m_data->qpos[x.hingeAdr] - m_model->qpos0[x.hingeAdr];
        if (x.parentJoint < 0 || m_joints[size_t(x.parentJoint)].a < 0) {
            a += x.spec.angle;
            break;
        }
        b = m_joints[size_t(x.parentJoint)].a;
    }
    return a;
}

void MujocoEngine::step()
{
    ready();
    if (!t_warning.empty())
        t_warning.clear();  // another world's, on this thread
    const int nq = m_model->nq, nv = m_model->nv;
    m_saved.resize(size_t(nq + 2 * nv));
    mju_copy(m_saved.data(), m_data->qpos, nq);
    mju_copy(m_saved.data() + nq, m_data->qvel, nv);
    mju_copy(m_saved.data() + nq + nv, m_data->qacc_warmstart, nv);
    const double t0 = m_data->time;
    // The damper can end a step past the motor's bound (a load that turns the joint away from `speed` within the
    // step): such a motor gives its bound outright. A motor at its bound that ends the step past `speed` is the
    // damper again. Each motor starts as it ended the last step (a held servo stays at its bound step after step),
    // and the step is taken again from the same state until every motor is what its step says.
    const size_t passes = 2 * m_joints.size();
    for (size_t pass = 0; pass <= passes; ++pass) {
        if (pass > 0) {
            mju_copy(m_data->qpos, m_saved.data(), nq);
            mju_copy(m_data->qvel, m_saved.data() + nq, nv);
            mju_copy(m_data->qacc_warmstart, m_saved.data() + nq + nv, nv);
            m_data->time = t0;
        }
        // The damper c (speed - w_end) solved implicitly, so that the constraint solver (contacts, limits) sees it:
        // (M + h c) (w_end - w) / h = c (speed - w) + the rest, which is the joint's armature h c and an applied
        // c (speed - w). Armature changes nothing else (MuJoCo adds it to the mass matrix's diagonal only).
        for (const Joint& j : m_joints) {
            const bool damper = j.motor && !j.atBound;
            const double w = m_saved[size_t(nq + j.dof)];
            m_model->dof_armature[j.dof] = damper ? m_dt * j.damping : 0.0;
            // A "simple" body's mass matrix is the constant dof_M0 (its armature included when it was compiled).
            m_model->dof_M0[j.dof] = m_M0[size_t(j.dof)] + m_model->dof_armature[j.dof];
            m_data->qfrc_applied[j.dof] = !j.motor ? 0.0 : damper ? j.damping * (j.speed - w) : j.boundTorque;
        }
        mj_step(m_model, m_data);  // the contacts and forces of the step's start, the state of its end
        bool again = false;
        for (Joint& j : m_joints) {
            if (!j.motor || pass == passes)
                continue;
            const double gapEnd = j.speed - m_data->qvel[j.dof];
            if (j.atBound ? gapEnd * j.boundTorque < 0.0  // passed `speed`
                          : std::abs(j.damping * gapEnd) > j.maxTorque * (1.0 + 1e-12)) {
                j.atBound = !j.atBound;
                again = true;
            }
        }
        if (!again)
            break;
    }
    refresh();
    mju_zero(m_data->xfrc_applied, 6 * m_model->nbody);
    noteWarnings();
}

void MujocoEngine::noteWarnings()
{
    if (!m_warning.isEmpty())
        return;
    static const std::pair<int, const char*> kinds[] = {
        {mjWARN_BADQACC, "the simulation went unstable (a bad acceleration): MuJoCo reset its state"},
        {mjWARN_BADQVEL, "the simulation went unstable (a bad velocity): MuJoCo reset its state"},
        {mjWARN_BADQPOS, "the simulation went unstable (a bad position): MuJoCo reset its state"},
        {mjWARN_CONTACTFULL, "too many contacts for MuJoCo's contact buffer"},
        {mjWARN_CNSTRFULL, "too many constraints for MuJoCo's constraint buffer"},
        {mjWARN_INERTIA, "a (near) singular inertia matrix"}};
    for (const auto& [kind, what] : kinds)
        if (m_data->warning[kind].number > 0) {
            m_warning = QStringLiteral("MuJoCo at %1 s: %2").arg(m_data->time).arg(QLatin1String(what));
            if (!t_warning.empty())  // MuJoCo's own words, from this thread's last warning
                m_warning += QStringLiteral(" (\"%1\")").arg(QString::fromStdString(t_warning).trimmed());
            return;
        }
}

int MujocoEngine::groundContacts(std::span<SimWorld::Contact> out)
{
    ready();
    int n = 0;
    for (int i = 0; i < m_data->ncon; ++i) {
        const mjContact& c = m_data->contact[i];
        if (c.efc_address < 0 || (c.geom1 == m_groundGeom) == (c.geom2 == m_groundGeom))
            continue;
        const int robot = c.geom1 == m_groundGeom ? c.geom2 : c.geom1;
        if (n < int(out.size())) {
            mjtNum f[6];
            mj_contactForce(m_model, m_data, i, f);  // in the contact frame: normal (geom1 to geom2), tangents
            const double sign = c.geom1 == m_groundGeom ? 1.0 : -1.0;  // on geom2
            const mjtNum* r = c.frame;
            SimWorld::Contact& k = out[size_t(n)];
            k.box = m_boxOfGeom[size_t(robot)];
            k.body = m_boxes[size_t(k.box)].body;
            k.point = Eigen::Vector2d(c.pos[0], c.pos[2]);
            k.force = sign *
                      Eigen::Vector2d(f[0] * r[0] + f[1] * r[3] + f[2] * r[6], f[0] * r[2] + f[1] * r[5] + f[2] * r[8]);
        }
        ++n;
    }
    return n;
}

}  // namespace

std::unique_ptr<SimWorld::Engine> makeMujocoEngine(double gravity, double timeStep, bool free)
{
    return std::make_unique<MujocoEngine>(gravity, timeStep, free);
}

}  // namespace gs
