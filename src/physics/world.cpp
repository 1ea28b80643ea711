#include "inpipe/physics/world.hpp"

#include <cmath>
#include <mutex>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "analytic_wall_collision.hpp"
#include "direct_contact_solver.hpp"
#include "wheel_creep_solver.hpp"

static_assert(sizeof(btScalar) == sizeof(double),
              "inpipe needs double-precision Bullet (pkg-config bullet-float64)");

namespace inpipe::physics {

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// Contacts against the wall mesh get their normals corrected at internal edges, so that a wheel
// rolling across a triangle edge does not see the edge as a bump (docs/background.md, Bullet: internal edges).
// Bullet only offers a global callback; it is stateless, so sharing it between worlds is safe.
bool adjust_internal_edge_contacts(btManifoldPoint& cp, const btCollisionObjectWrapper* w0,
                                   int part0, int index0, const btCollisionObjectWrapper* w1,
                                   int part1, int index1) {
  const auto is_mesh = [](const btCollisionObjectWrapper* w) {
    return w->getCollisionObject()->getCollisionShape()->getShapeType() ==
           TRIANGLE_MESH_SHAPE_PROXYTYPE;
  };
  if (is_mesh(w0)) {
    btAdjustInternalEdgeContacts(cp, w0, w1, part0, index0);
  } else if (is_mesh(w1)) {
    btAdjustInternalEdgeContacts(cp, w1, w0, part1, index1);
  }
  return true;
}

// A wheel sphere inside the faceted wall keeps, besides the touching point, cached manifold points
// on neighbouring triangles that carry no impulse but cost solver rows. Only points closer than
// this reach the solver (what that saves and that the trajectory is unchanged: docs/performance.md,
// "What a tick costs, and why", and docs/physics-findings.md section 5).
constexpr double kContactProcessingThreshold_m = 2.0e-4;

// The collision group of the analytic wall (when the wall has analytic pieces): only the wheels meet it.
constexpr int kAnalyticGroup = 64;
// The static objects' broadphase mask: the robot's colliders (and ray tests), never another static
// object. Two chunks, or a chunk and the analytic wall, would otherwise make a pair of their own for
// every pair of overlapping boxes, an empty collision every step
// (docs/performance.md, "The new path's tick, profiled").
constexpr int kStaticMask = btBroadphaseProxy::AllFilter ^ (btBroadphaseProxy::StaticFilter | kAnalyticGroup);

// A static object never moves: with the direct solve Bullet need not recompute its box every step
// (see create_world). Bullet's own solvers keep the old way: their rows come in the broadphase's
// pair order, which sleeping static boxes change, and today's path stays byte-identical.
void make_static(btCollisionObject& object, bool direct) {
  if (direct) object.setActivationState(ISLAND_SLEEPING);
}

}  // namespace

struct WallChunk {
  Surface surface = Surface::pipe_wall;
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> array;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  std::unique_ptr<btTriangleInfoMap> edge_info;
};

struct Wall::Impl {
  std::vector<WallChunk> chunks;
  std::unique_ptr<AnalyticWall> analytic;  // WallSpec::analytic, when it has pieces
  std::unique_ptr<AnalyticWallShape> analytic_shape;
};

Wall::Wall(const WallSpec& spec) : impl_(std::make_unique<Impl>()), friction_(spec.friction) {
  impl_->chunks.resize(spec.chunks.size());
  for (std::size_t c = 0; c < spec.chunks.size(); ++c) {
    const Mesh& mesh = spec.chunks[c];
    WallChunk& w = impl_->chunks[c];
    w.surface = mesh.surface;
    w.vertices.reserve(mesh.vertices_W.size() * 3);
    for (const auto& v : mesh.vertices_W) {
      w.vertices.push_back(v.x());
      w.vertices.push_back(v.y());
      w.vertices.push_back(v.z());
    }
    w.indices.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles) w.indices.insert(w.indices.end(), t.begin(), t.end());
    w.array = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangles.size()), w.indices.data(), 3 * sizeof(int),
        static_cast<int>(mesh.vertices_W.size()), w.vertices.data(), 3 * sizeof(btScalar));
    w.shape = std::make_unique<btBvhTriangleMeshShape>(w.array.get(), true);
    w.edge_info = std::make_unique<btTriangleInfoMap>();
    btGenerateInternalEdgeInfo(w.shape.get(), w.edge_info.get());
    triangles_ += mesh.triangles.size();
  }
  if (!spec.analytic.pieces.empty()) {
    impl_->analytic = std::make_unique<AnalyticWall>(spec.analytic);
    impl_->analytic_shape = std::make_unique<AnalyticWallShape>(*impl_->analytic);
  }
}

bool Wall::has_analytic() const { return impl_->analytic != nullptr; }

Wall::~Wall() = default;

struct PhysicsWorld::Impl {
  AnalyticWallSphereAlgorithm::CreateFunc analytic_create;  // registered when the wall has pieces
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  // Bullet's, WheelCreepSolver (step.wheel_lateral) or DirectContactSolver (step.contact)
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::shared_ptr<const Wall> wall;
  bool analytic = false;  // the wall has analytic pieces (set by add_wall)
  bool direct = false;    // StepSpec::contact.kind is direct (set by create_world)
  std::vector<std::unique_ptr<btCollisionObject>> wall_objects;
  std::vector<const btCollisionObject*> ray_only;  // wall objects kept out of the world (add_wall)
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btCapsuleShapeX> body_shape;
  std::unique_ptr<btSphereShape> wheel_shape;
  std::unique_ptr<btMultiBodyLinkCollider> base_collider;
  int arms = 3;  // 3 + MultibodySpec::more_arms.size(): links 0..arms-1 arms, arms..2 arms-1 wheels
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> wheel_colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;

  // The construction steps, in the order the constructor calls them (Bullet's results depend on
  // the order objects are added in).
  void create_world(const StepSpec& step);
  void add_wall(std::shared_ptr<const Wall> shared_wall);
  void build_body(const MultibodySpec& r);
  void set_initial_state(const InitialState& init);
  void add_colliders(const MultibodySpec& r);
  void add_body_to_world();
  void add_joint_limits(const MultibodySpec& r);
  void update_transforms();

  ~Impl() {
    for (auto& l : limits)
      if (l) world->removeMultiBodyConstraint(l.get());
    for (auto& c : wheel_colliders)
      if (c) world->removeCollisionObject(c.get());
    if (base_collider) world->removeCollisionObject(base_collider.get());
    if (body) world->removeMultiBody(body.get());
    for (auto& w : wall_objects)
      if (w->getBroadphaseHandle()) world->removeCollisionObject(w.get());  // not the ray-only chunks
  }
};

void PhysicsWorld::Impl::create_world(const StepSpec& step) {
  if (step.contact.kind == ContactSolverKind::direct)
    solver = std::make_unique<DirectContactSolver>(step.wheel_lateral, step.contact.settings);
  else if (step.wheel_lateral.kind == WheelLateral::creep)
    solver = std::make_unique<WheelCreepSolver>(step.wheel_lateral);
  else
    solver = std::make_unique<btMultiBodyConstraintSolver>();
  world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, solver.get(), &collision_config);
  world->setGravity(bt(step.gravity_W));
  world->getSolverInfo().m_numIterations = step.solver_iterations;
  // With the direct solve only active objects get their boxes recomputed each step: the robot's
  // colliders, not the wall's chunks (make_static), whose number grows with the network.
  direct = step.contact.kind == ContactSolverKind::direct;
  if (direct) world->setForceUpdateAllAabbs(false);
  // Two friction directions per contact, solved together as a friction cone, stated explicitly
  // (docs/physics-findings.md section 5).
  world->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  // Bullet's contact callback is one process-wide pointer, the same for every world: set once, so
  // that worlds built on other threads while one steps do not write it under a running step.
  static std::once_flag callback_set;
  std::call_once(callback_set, [] { gContactAddedCallback = adjust_internal_edge_contacts; });
}

// The shared chunks, each as a static collision object of this world. Bullet's collision objects
// take a non-const shape pointer but only read it during collision detection. With the analytic
// wall the wheels meet it (collision group kAnalyticGroup) instead of the meshed pipe wall, the
// hull meets neither (see add_colliders), and the pipe wall's chunks stay out of the world.
void PhysicsWorld::Impl::add_wall(std::shared_ptr<const Wall> shared_wall) {
  wall = std::move(shared_wall);
  analytic = wall->has_analytic();
  for (const WallChunk& c : wall->impl().chunks) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(const_cast<btBvhTriangleMeshShape*>(c.shape.get()));
    object->setFriction(wall->friction());
    object->setUserIndex(c.surface == Surface::pipe_wall ? kSurfacePipeWall : kSurfaceObstacle);
    object->setRollingFriction(0.0);
    object->setSpinningFriction(0.0);
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT |
                              btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    if (analytic && c.surface == Surface::pipe_wall) {
      // Nothing collides with the meshed pipe wall here: it stays out of the world, whose per-step
      // loops run over every object it holds, and answers ray_cast only.
      ray_only.push_back(object.get());
    } else {
      make_static(*object, direct);
      world->addCollisionObject(object.get(), btBroadphaseProxy::StaticFilter, kStaticMask);
    }
    wall_objects.push_back(std::move(object));
  }
  if (analytic) {
    register_analytic_wall(dispatcher, analytic_create);
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(const_cast<AnalyticWallShape*>(wall->impl().analytic_shape.get()));
    object->setFriction(wall->friction());
    object->setRollingFriction(0.0);
    object->setSpinningFriction(0.0);
    object->setUserIndex(kSurfacePipeWall);
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    make_static(*object, direct);
    world->addCollisionObject(object.get(), kAnalyticGroup, kStaticMask);
    wall_objects.push_back(std::move(object));
  }
}

// Robot multibody: base + N arms + N wheels (N = 3 for the paper's robot). No sleeping.
void PhysicsWorld::Impl::build_body(const MultibodySpec& r) {
  arms = 3 + static_cast<int>(r.more_arms.size());
  body = std::make_unique<btMultiBody>(2 * arms, r.base_mass_kg, bt(r.base_inertia_kgm2), r.fixed_base, false);
  btMultiBody* mb = body.get();
  for (int i = 0; i < arms; ++i) {
    const ArmSpec& arm = i < 3 ? r.arms[i] : r.more_arms[i - 3];
    // Arm frame axes in the body frame: (x, u_i, w_i) with u_i radial at mu_i, w_i = x cross u_i,
    // i.e. Rx(mu_i). Bullet wants the rotation that maps parent coordinates into this frame.
    const btQuaternion parent_to_arm(btVector3(1, 0, 0), -arm.mu_rad);
    // The arm lies along -x at beta = 0; rotating about -w_i raises it toward +u_i.
    mb->setupRevolute(i, r.arm_mass_kg, bt(r.arm_inertia_kgm2), -1, parent_to_arm,
                      btVector3(0, 0, -1), bt(arm.pivot_B),
                      btVector3(-r.arm_com_from_pivot_m, 0, 0), true);
    // Wheel on the arm tip; its axle is +w_i so that a positive rate rolls the robot forward.
    mb->setupRevolute(arms + i, r.wheel_mass_kg, bt(r.wheel_inertia_kgm2), i, btQuaternion::getIdentity(),
                      btVector3(0, 0, 1),
                      btVector3(-(r.arm_length_m - r.arm_com_from_pivot_m), 0, 0),
                      btVector3(0, 0, 0), true);
  }
  mb->finalizeMultiDof();
  // Bullet's biasing defaults, overridden (docs/background.md, Bullet): hidden damping, speed clamp, sleeping.
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  mb->setMaxCoordinateVelocity(1.0e6);
  mb->setCanSleep(false);
  mb->setHasSelfCollision(false);
  mb->setUseGyroTerm(true);
}

void PhysicsWorld::Impl::set_initial_state(const InitialState& init) {
  btMultiBody* mb = body.get();
  const Eigen::Quaterniond q_WB(init.X_WB.rotation());
  mb->setBasePos(bt(init.X_WB.translation()));
  mb->setWorldToBaseRot(btQuaternion(q_WB.x(), q_WB.y(), q_WB.z(), q_WB.w()).inverse());
  mb->setBaseVel(bt(init.v_WB_W));
  mb->setBaseOmega(btVector3(0, 0, 0));
  if (static_cast<int>(init.more_beta_rad.size()) != arms - 3)
    throw std::invalid_argument("InitialState: " + std::to_string(init.more_beta_rad.size()) +
                                " more_beta_rad for " + std::to_string(arms - 3) + " more arms");
  for (int i = 0; i < arms; ++i) {
    mb->setJointPos(i, i < 3 ? init.beta_rad[i] : init.more_beta_rad[i - 3]);
    mb->setJointVel(i, 0.0);
    mb->setJointPos(arms + i, 0.0);
    mb->setJointVel(arms + i, 0.0);
  }
}

// Colliders: capsule hull, sphere wheels (docs/background.md, Bullet: spheres roll smoothly on meshes). Arms have none.
void PhysicsWorld::Impl::add_colliders(const MultibodySpec& r) {
  btMultiBody* mb = body.get();
  const double cyl = std::max(0.0, r.body_length_m - 2.0 * r.body_radius_m);
  body_shape = std::make_unique<btCapsuleShapeX>(r.body_radius_m, cyl);
  base_collider = std::make_unique<btMultiBodyLinkCollider>(mb, -1);
  base_collider->setCollisionShape(body_shape.get());
  base_collider->setFriction(r.body_friction);
  base_collider->setContactProcessingThreshold(kContactProcessingThreshold_m);
  base_collider->setActivationState(DISABLE_DEACTIVATION);
  // With the analytic wall the hull meets obstacle and sediment chunks only, not the meshed pipe
  // wall: over the scenario catalog no hull point on the pipe wall ever came within the contact
  // processing threshold (docs/performance.md, "The new path's tick, profiled"), and the pair cost
  // a BVH walk every step. The meshed pipe wall then stays only for ray tests (add_wall).
  world->addCollisionObject(base_collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::StaticFilter);
  mb->setBaseCollider(base_collider.get());
  wheel_shape = std::make_unique<btSphereShape>(r.wheel_radius_m);
  wheel_colliders.resize(arms);
  for (int i = 0; i < arms; ++i) {
    auto& col = wheel_colliders[i];
    col = std::make_unique<btMultiBodyLinkCollider>(mb, arms + i);
    col->setCollisionShape(wheel_shape.get());
    col->setFriction(r.wheel_friction);
    col->setRollingFriction(0.0);
    col->setSpinningFriction(0.0);
    col->setContactProcessingThreshold(kContactProcessingThreshold_m);
    col->setActivationState(DISABLE_DEACTIVATION);
    world->addCollisionObject(col.get(), btBroadphaseProxy::DefaultFilter,
                              btBroadphaseProxy::StaticFilter | (analytic ? kAnalyticGroup : 0));
    mb->getLink(arms + i).m_collider = col.get();
  }
}

// The multibody joins the world; the creep or direct solver learns which links are its wheels.
void PhysicsWorld::Impl::add_body_to_world() {
  btMultiBody* mb = body.get();
  world->addMultiBody(mb);
  std::vector<int> wheel_links;
  for (int i = 0; i < arms; ++i) wheel_links.push_back(arms + i);
  if (auto* creep = dynamic_cast<WheelCreepSolver*>(solver.get())) creep->attach(mb, wheel_links);
  if (auto* direct = dynamic_cast<DirectContactSolver*>(solver.get())) direct->attach(mb, wheel_links);
}

void PhysicsWorld::Impl::add_joint_limits(const MultibodySpec& r) {
  limits.resize(arms);
  for (int i = 0; i < arms; ++i) {
    limits[i] = std::make_unique<btMultiBodyJointLimitConstraint>(body.get(), i, r.beta_min_rad, r.beta_max_rad);
    world->addMultiBodyConstraint(limits[i].get());
  }
}

// Colliders start at the origin unless the link transforms are computed once (docs/background.md, Bullet).
void PhysicsWorld::Impl::update_transforms() {
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  body->forwardKinematics(scratch_q, scratch_v);
  body->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
}

PhysicsWorld::PhysicsWorld(const MultibodySpec& r, std::shared_ptr<const Wall> wall, const StepSpec& step,
                           const InitialState& init)
    : impl_(std::make_unique<Impl>()), step_(step) {
  Impl& m = *impl_;
  m.create_world(step);
  m.add_wall(std::move(wall));
  m.build_body(r);
  m.set_initial_state(init);
  m.add_colliders(r);
  m.add_body_to_world();
  m.add_joint_limits(r);
  m.update_transforms();
}

PhysicsWorld::~PhysicsWorld() = default;

int PhysicsWorld::arm_count() const { return impl_->arms; }
void PhysicsWorld::add_arm_torque(int arm, double torque_Nm) { impl_->body->addJointTorque(arm, torque_Nm); }
void PhysicsWorld::add_wheel_torque(int wheel, double torque_Nm) {
  impl_->body->addJointTorque(impl_->arms + wheel, torque_Nm);
}
void PhysicsWorld::add_base_force_W(const Eigen::Vector3d& f) { impl_->body->addBaseForce(bt(f)); }

void PhysicsWorld::step() {
  // maxSubSteps = 0: Bullet runs exactly one internal step of dt (no interpolation).
  const int n = impl_->world->stepSimulation(step_.dt_s, 0, step_.dt_s);
  if (n != 1) throw std::logic_error("Bullet ran " + std::to_string(n) + " steps in one tick");
  ++steps_;
}

RobotState PhysicsWorld::read_state() const {
  const btMultiBody* mb = impl_->body.get();
  RobotState s;
  const btQuaternion q = mb->getWorldToBaseRot().inverse();
  s.X_WB = Eigen::Isometry3d::Identity();
  s.X_WB.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  s.X_WB.translation() = eig(mb->getBasePos());
  s.v_WB_W = eig(mb->getBaseVel());
  s.w_WB_W = eig(mb->getBaseOmega());
  const int n = impl_->arms;
  for (int i = 0; i < 3; ++i) {
    s.beta_rad[i] = mb->getJointPos(i);
    s.beta_rate_rad_s[i] = mb->getJointVel(i);
    s.wheel_angle_rad[i] = mb->getJointPos(n + i);
    s.wheel_rate_rad_s[i] = mb->getJointVel(n + i);
    s.wheel_centre_W[i] = eig(impl_->wheel_colliders[i]->getWorldTransform().getOrigin());
    s.arm_pivot_W[i] = eig(mb->localPosToWorld(i, mb->getLink(i).m_dVector * -1.0));
  }
  return s;
}

ArmStates PhysicsWorld::read_arm_states() const {
  const btMultiBody* mb = impl_->body.get();
  const int n = impl_->arms;
  ArmStates s;
  for (int i = 0; i < n; ++i) {
    s.beta_rad.push_back(mb->getJointPos(i));
    s.beta_rate_rad_s.push_back(mb->getJointVel(i));
    s.wheel_angle_rad.push_back(mb->getJointPos(n + i));
    s.wheel_rate_rad_s.push_back(mb->getJointVel(n + i));
    s.wheel_centre_W.push_back(eig(impl_->wheel_colliders[i]->getWorldTransform().getOrigin()));
    s.arm_pivot_W.push_back(eig(mb->localPosToWorld(i, mb->getLink(i).m_dVector * -1.0)));
  }
  return s;
}

Eigen::Vector3d PhysicsWorld::read_base_velocity_W() const { return eig(impl_->body->getBaseVel()); }

namespace {

// The contacts of wheels 0..wheels-1 into out[0..wheels-1] (zeroed by the caller).
void sum_wheel_contacts(const btCollisionDispatcher& dispatcher,
                        const std::vector<std::unique_ptr<btMultiBodyLinkCollider>>& wheel_colliders, double dt_s,
                        int wheels, WheelContact* out) {
  const int n = dispatcher.getNumManifolds();
  for (int k = 0; k < n; ++k) {
    const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(k);
    for (int i = 0; i < wheels; ++i) {
      const btCollisionObject* wheel = wheel_colliders[i].get();
      if (pm->getBody0() != wheel && pm->getBody1() != wheel) continue;
      btVector3 lateral(0, 0, 0), normal(0, 0, 0);
      // Bullet's normal points from body B toward body A; the force on the wheel points away from
      // the wall, i.e. along the normal if the wheel is body A.
      const double sign = pm->getBody0() == wheel ? 1.0 : -1.0;
      for (int p = 0; p < pm->getNumContacts(); ++p) {
        const btManifoldPoint& cp = pm->getContactPoint(p);
        if (cp.getAppliedImpulse() <= 0.0) continue;  // a point the solver did not push on
        ++out[i].points;
        out[i].normal_force_N += cp.getAppliedImpulse() / dt_s;
        normal += cp.m_normalWorldOnB * (cp.getAppliedImpulse() / dt_s);
        lateral += (cp.m_appliedImpulseLateral1 * cp.m_lateralFrictionDir1 +
                    cp.m_appliedImpulseLateral2 * cp.m_lateralFrictionDir2) / dt_s;
      }
      out[i].friction_force_N += lateral.length();
      out[i].force_W += sign * (eig(normal) + eig(lateral));
    }
  }
}

}  // namespace

std::array<WheelContact, 3> PhysicsWorld::read_wheel_contacts() const {
  std::array<WheelContact, 3> out{};
  sum_wheel_contacts(impl_->dispatcher, impl_->wheel_colliders, step_.dt_s, 3, out.data());
  return out;
}

std::vector<WheelContact> PhysicsWorld::read_all_wheel_contacts() const {
  std::vector<WheelContact> out(impl_->arms);
  sum_wheel_contacts(impl_->dispatcher, impl_->wheel_colliders, step_.dt_s, impl_->arms, out.data());
  return out;
}

BodyContact PhysicsWorld::read_body_contact() const {
  BodyContact out;
  const Impl& m = *impl_;
  const int n = m.dispatcher.getNumManifolds();
  for (int k = 0; k < n; ++k) {
    const btPersistentManifold* pm = m.dispatcher.getManifoldByIndexInternal(k);
    if (pm->getBody0() != m.base_collider.get() && pm->getBody1() != m.base_collider.get()) continue;
    for (int p = 0; p < pm->getNumContacts(); ++p) {
      const btManifoldPoint& cp = pm->getContactPoint(p);
      if (cp.getAppliedImpulse() <= 0.0) continue;
      ++out.points;
      out.normal_force_N += cp.getAppliedImpulse() / step_.dt_s;
    }
  }
  return out;
}

std::vector<ContactPoint> PhysicsWorld::read_contact_points() const {
  std::vector<ContactPoint> out;
  const Impl& m = *impl_;
  const auto robot_collider = [&](const btCollisionObject* o) {
    if (o == m.base_collider.get()) return -1;
    for (int i = 0; i < m.arms; ++i)
      if (o == m.wheel_colliders[i].get()) return i;
    return -2;
  };
  const auto chunk_of = [&](const btCollisionObject* o) {
    for (std::size_t c = 0; c < m.wall_objects.size(); ++c)
      if (o == m.wall_objects[c].get()) return static_cast<int>(c);
    return -1;
  };
  const int n = m.dispatcher.getNumManifolds();
  for (int k = 0; k < n; ++k) {
    const btPersistentManifold* pm = m.dispatcher.getManifoldByIndexInternal(k);
    int collider = robot_collider(pm->getBody0());
    bool robot_is_a = true;
    if (collider == -2) {
      collider = robot_collider(pm->getBody1());
      robot_is_a = false;
    }
    if (collider == -2) continue;
    const int chunk = chunk_of(robot_is_a ? pm->getBody1() : pm->getBody0());
    for (int p = 0; p < pm->getNumContacts(); ++p) {
      const btManifoldPoint& cp = pm->getContactPoint(p);
      ContactPoint c;
      c.collider = collider;
      c.chunk = chunk;
      // Bullet's normal points from B toward A.
      c.normal_W = (robot_is_a ? 1.0 : -1.0) * eig(cp.m_normalWorldOnB);
      c.point_on_wall_W = eig(robot_is_a ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA());
      c.triangle = robot_is_a ? cp.m_index1 : cp.m_index0;
      c.distance_m = cp.getDistance();
      c.normal_impulse_Ns = cp.getAppliedImpulse();
      c.lateral_impulse_Ns = std::hypot(cp.m_appliedImpulseLateral1, cp.m_appliedImpulseLateral2);
      out.push_back(c);
    }
  }
  return out;
}

std::array<double, 3> PhysicsWorld::read_arm_limit_impulses() const {
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) {
    // Bullet declares the getter non-const; it only reads.
    auto* l = const_cast<btMultiBodyJointLimitConstraint*>(impl_->limits[i].get());
    for (int row = 0; row < l->getNumRows(); ++row) out[i] += l->getAppliedImpulse(row);
  }
  return out;
}

ContactSolveStats PhysicsWorld::read_contact_solve() const {
  if (const auto* direct = dynamic_cast<const DirectContactSolver*>(impl_->solver.get())) return direct->stats();
  return ContactSolveStats{};
}

std::optional<Eigen::Vector3d> PhysicsWorld::ray_cast(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const {
  const btVector3 a(from_W.x(), from_W.y(), from_W.z()), b(to_W.x(), to_W.y(), to_W.z());
  btCollisionWorld::ClosestRayResultCallback hit(a, b);
  impl_->world->rayTest(a, b, hit);
  // The chunks kept out of the world: the same callback keeps the closest hit of all.
  btTransform from, to;
  from.setIdentity();
  to.setIdentity();
  from.setOrigin(a);
  to.setOrigin(b);
  for (const btCollisionObject* o : impl_->ray_only)
    btCollisionWorld::rayTestSingle(from, to, const_cast<btCollisionObject*>(o), o->getCollisionShape(), o->getWorldTransform(), hit);
  if (!hit.hasHit()) return std::nullopt;
  return Eigen::Vector3d(hit.m_hitPointWorld.x(), hit.m_hitPointWorld.y(), hit.m_hitPointWorld.z());
}

bool PhysicsWorld::state_is_finite() const {
  const btMultiBody* mb = impl_->body.get();
  bool ok = std::isfinite(mb->getBasePos().length2()) && std::isfinite(mb->getBaseVel().length2()) &&
            std::isfinite(mb->getBaseOmega().length2());
  for (int i = 0; i < mb->getNumLinks(); ++i)
    ok = ok && std::isfinite(mb->getJointPos(i)) && std::isfinite(mb->getJointVel(i));
  // The direct solve's own figures: a non-finite solve is a fault even before the state shows it.
  if (const auto* direct = dynamic_cast<const DirectContactSolver*>(impl_->solver.get()))
    ok = ok && direct->stats().steps_non_finite == 0;
  return ok;
}

}  // namespace inpipe::physics
