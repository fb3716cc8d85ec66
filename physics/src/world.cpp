#include "collbing/physics/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

#include "collbing/base/hash.h"

#if defined(__linux__) && !defined(COLLBING_BOX2D_PROFILE)
// Box2D 2.4 times every island of every step with b2Timer (gettimeofday, about 20 ns a call
// here): six calls per island, and every free robot is an island of its own, so with many
// robots the profiler alone took about 40% of a step. Its figures only fill b2Profile, which
// nothing in collbing reads. libbox2d calls b2Timer through its PLT, so these definitions
// replace the library's for the whole process and the timer costs nothing. Simulation results
// do not change. Configure with -DCOLLBING_BOX2D_PROFILE=ON to keep Box2D's own timers (for
// b2World::GetProfile).
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const {
  return 0.0f;
}
#endif

namespace collbing::physics {
namespace {

// b2BodyUserData::pointer = (kind << 32) | index. Ground (no fixtures) is 0.
std::uintptr_t encode(HitKind kind, std::uint32_t index) {
  return (static_cast<std::uintptr_t>(kind) << 32) | index;
}
HitKind kindOf(std::uintptr_t tag) {
  return static_cast<HitKind>((tag >> 32) & 0xff);
}
std::uint32_t indexOf(std::uintptr_t tag) {
  return static_cast<std::uint32_t>(tag & 0xffffffffu);
}

b2Vec2 toB2(Vec2 v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y)};
}
Vec2 fromB2(b2Vec2 v) {
  return {v.x, v.y};
}

struct ClosestRay : b2RayCastCallback {
  const b2Body* skip_a = nullptr;
  const b2Body* skip_b = nullptr;
  b2Fixture* fixture = nullptr;
  b2Vec2 point{0.0f, 0.0f};
  float fraction = 1.0f;

  float ReportFixture(b2Fixture* f, const b2Vec2& p, const b2Vec2&, float frac) override {
    const b2Body* body = f->GetBody();
    if (body == skip_a || body == skip_b) {
      return -1.0f;  // filter: ignore and continue
    }
    fixture = f;
    point = p;
    fraction = frac;
    return frac;  // clip the ray: only closer hits are reported from now on
  }
};

/// The fixtures whose fat AABBs overlap a query box, except two bodies' (the caster and what it
/// holds). Fixed capacity: no allocation; `overflow` says some were left out.
struct Candidates : b2QueryCallback {
  static constexpr int kCapacity = 32;
  const b2Body* skip_a = nullptr;
  const b2Body* skip_b = nullptr;
  b2Fixture* fixtures[kCapacity];  // the first `count` are set
  // Where each candidate is and how far its shape reaches from there (infinite: unknown).
  double x[kCapacity];
  double y[kCapacity];
  double extent[kCapacity];
  int count = 0;
  bool overflow = false;

  bool ReportFixture(b2Fixture* f) override {
    return report(f, 0.0, 0.0, std::numeric_limits<double>::infinity());
  }
  // The circle every ray lies in: a candidate whose bounding circle misses it is left out
  // (the query box's corners and its grid cells reach further than the rays).
  double centre_x = 0.0;
  double centre_y = 0.0;
  double reach = std::numeric_limits<double>::infinity();

  bool report(b2Fixture* f, double cx, double cy, double extent_m) {
    const b2Body* body = f->GetBody();
    if (body == skip_a || body == skip_b) {
      return true;
    }
    if (std::isfinite(extent_m)) {
      const double dx = cx - centre_x;
      const double dy = cy - centre_y;
      const double r = reach + extent_m;
      if (dx * dx + dy * dy > r * r) {
        return true;
      }
    }
    if (count == kCapacity) {
      overflow = true;
      return false;  // stop the query
    }
    fixtures[count] = f;
    x[count] = cx;
    y[count] = cy;
    extent[count] = extent_m;
    ++count;
    return true;
  }
};

RayHit hitFrom(b2Fixture* fixture, b2Vec2 point, Vec2 from) {
  RayHit hit;
  const std::uintptr_t tag = fixture->GetBody()->GetUserData().pointer;
  hit.kind = kindOf(tag);
  hit.id = indexOf(tag);
  hit.point = fromB2(point);
  hit.distance = dist(from, hit.point);
  return hit;
}

/// Largest distance from a fixture's body origin to any point of its shape (m).
float extentOf(const b2Fixture* f) {
  const b2Shape* shape = f->GetShape();
  if (shape->GetType() == b2Shape::e_circle) {
    const auto* c = static_cast<const b2CircleShape*>(shape);
    return c->m_p.Length() + c->m_radius;
  }
  if (shape->GetType() == b2Shape::e_polygon) {
    const auto* poly = static_cast<const b2PolygonShape*>(shape);
    float r = 0.0f;
    for (int i = 0; i < poly->m_count; ++i) {
      r = std::max(r, poly->m_vertices[i].Length());
    }
    return r + poly->m_radius;
  }
  return std::numeric_limits<float>::infinity();  // not used by World
}

/// A uniform grid of the dynamic bodies' positions, rebuilt after every turn, that finds the
/// bodies near a ray fan with a few cell look-ups instead of a walk down Box2D's tree. Static
/// bodies (the four walls) are kept in a short list and tested directly.
class BodyGrid {
 public:
  struct Entry {
    float x = 0.0f;
    float y = 0.0f;
    float extent = 0.0f;
    b2Fixture* fixture = nullptr;
  };

  /// Sizes the grid for an arena of `width` x `height` m (plus `border` on every side) holding
  /// about `bodies` bodies.
  void configure(double width, double height, double border, std::size_t bodies) {
    cell_ = 1.0;
    // Few bodies on a large floor: coarser cells keep the rebuild's prefix sum short.
    const double max_cells = std::max<double>(1024.0, 4.0 * static_cast<double>(bodies));
    const double area = (width + 2 * border) * (height + 2 * border);
    cell_ = std::max(cell_, std::sqrt(area / max_cells));
    origin_x_ = -border;
    origin_y_ = -border;
    nx_ = std::max(1, static_cast<int>(std::ceil((width + 2 * border) / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((height + 2 * border) / cell_)));
    inv_cell_ = 1.0 / cell_;
    start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
  }

  /// Rebuilds from the bodies' current positions (a counting sort by cell; within a cell the
  /// entries keep the order of `dynamic`).
  void rebuild(const std::vector<b2Fixture*>& dynamic, const std::vector<float>& extents) {
    const std::size_t n = dynamic.size();
    cells_of_.resize(n);
    std::fill(start_.begin(), start_.end(), 0u);
    max_extent_ = 0.0f;
    for (std::size_t i = 0; i < n; ++i) {
      const b2Vec2 p = dynamic[i]->GetBody()->GetPosition();
      const std::uint32_t c = cellIndex(p.x, p.y);
      cells_of_[i] = c;
      ++start_[c + 1];
      max_extent_ = std::max(max_extent_, extents[i]);
    }
    for (std::size_t c = 1; c < start_.size(); ++c) {
      start_[c] += start_[c - 1];
    }
    entries_.resize(n);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const b2Vec2 p = dynamic[i]->GetBody()->GetPosition();
      entries_[fill_[cells_of_[i]]++] = {p.x, p.y, extents[i], dynamic[i]};
    }
    valid_ = true;
  }
  void invalidate() { valid_ = false; }
  bool valid() const { return valid_; }

  /// Calls visit(entry) for every dynamic body whose shape's bounding box may overlap
  /// [lo, hi] (a superset), cell by cell.
  template <class Visit>
  void query(double lo_x, double lo_y, double hi_x, double hi_y, Visit&& visit) const {
    const double e = max_extent_;
    const int x0 = column(lo_x - e);
    const int x1 = column(hi_x + e);
    const int y0 = row(lo_y - e);
    const int y1 = row(hi_y + e);
    for (int y = y0; y <= y1; ++y) {
      const std::size_t row_start = static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_);
      const std::uint32_t end = start_[row_start + static_cast<std::size_t>(x1) + 1];
      for (std::uint32_t k = start_[row_start + static_cast<std::size_t>(x0)]; k < end; ++k) {
        const Entry& en = entries_[k];
        if (en.x + en.extent >= lo_x && en.x - en.extent <= hi_x && en.y + en.extent >= lo_y &&
            en.y - en.extent <= hi_y) {
          visit(en);
        }
      }
    }
  }

 private:
  int clampCell(double v, int n) const {
    if (!(v >= 0.0)) {
      return 0;  // below the grid, or NaN
    }
    return v >= n ? n - 1 : static_cast<int>(v);
  }
  int column(double x) const { return clampCell((x - origin_x_) * inv_cell_, nx_); }
  int row(double y) const { return clampCell((y - origin_y_) * inv_cell_, ny_); }
  std::uint32_t cellIndex(float x, float y) const {
    return static_cast<std::uint32_t>(row(y) * nx_ + column(x));
  }

  double cell_ = 1.0;
  double inv_cell_ = 1.0;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  int nx_ = 1;
  int ny_ = 1;
  float max_extent_ = 0.0f;
  bool valid_ = false;
  std::vector<std::uint32_t> start_;  // entries of cell c: [start_[c], start_[c + 1])
  std::vector<std::uint32_t> fill_;
  std::vector<std::uint32_t> cells_of_;
  std::vector<Entry> entries_;
};

}  // namespace

struct World::Impl {
  struct Robot {
    b2Body* body = nullptr;
    Vec2 command;
    double heading = 0.0;
    bool failed = false;
    std::optional<BlockId> held;
    b2Joint* weld = nullptr;
  };
  struct Block {
    b2Body* body = nullptr;
    ObjectKind kind;
    b2FrictionJoint* friction = nullptr;
    float max_force = 0.0f;
    float max_torque = 0.0f;
    std::optional<RobotId> holder;
    bool identified = false;
  };

  explicit Impl(const EnvironmentDef& e) : env(e), world(b2Vec2(0.0f, 0.0f)) {
    // World never applies forces or torques (robots are driven by velocity, blocks held by
    // joints), so there is nothing to clear after a step; skipping b2World::ClearForces saves a
    // walk over every body per step. Anything that adds ApplyForce must call ClearForces.
    world.SetAutoClearForces(false);
  }

  EnvironmentDef env;
  b2World world;
  b2Body* ground = nullptr;
  std::vector<b2Body*> bodies;  // creation order: walls, blocks, robots
  // For castRays: the static fixtures (walls), the dynamic ones (blocks, robots) with their
  // extents, and the grid of the dynamic ones, valid while no body has moved or been added.
  std::vector<b2Fixture*> static_fixtures;
  std::vector<b2Fixture*> dynamic_fixtures;
  std::vector<float> dynamic_extents;
  BodyGrid grid;
  std::size_t grid_robots = 0;  // robots when the grid was last sized
  std::vector<Robot> robots;
  std::vector<Block> blocks;
  base::Turn turn = 0;
  // See World::version(). Atomic: robots stepped on several threads read it (the sonar's cache)
  // while one of them grabs or releases.
  std::atomic<std::uint64_t> version{0};

  Robot& robot(RobotId id) {
    assert(id.value < robots.size());
    return robots[id.value];
  }
  const Robot& robot(RobotId id) const {
    assert(id.value < robots.size());
    return robots[id.value];
  }
  Block& block(BlockId id) {
    assert(id.value < blocks.size());
    return blocks[id.value];
  }
  const Block& block(BlockId id) const {
    assert(id.value < blocks.size());
    return blocks[id.value];
  }

  void addDynamic(b2Fixture* f) {
    dynamic_fixtures.push_back(f);
    dynamic_extents.push_back(extentOf(f));
    grid.invalidate();
  }

  void addWall(std::uint32_t index, Vec2 centre, Vec2 half) {
    b2BodyDef bd;
    bd.type = b2_staticBody;
    bd.position = toB2(centre);
    bd.userData.pointer = encode(HitKind::Wall, index);
    b2Body* body = world.CreateBody(&bd);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(half.x), static_cast<float>(half.y));
    b2FixtureDef fd;
    fd.shape = &box;
    fd.friction = 0.3f;
    static_fixtures.push_back(body->CreateFixture(&fd));
    bodies.push_back(body);
  }

  void addBlock(const BlockDef& def) {
    const BlockSettings& s = env.block_settings;
    const auto index = static_cast<std::uint32_t>(blocks.size());
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = toB2(def.position);
    bd.angle = static_cast<float>(def.angle);
    bd.userData.pointer = encode(HitKind::Block, index);
    b2Body* body = world.CreateBody(&bd);
    b2PolygonShape box;
    const auto half = static_cast<float>(0.5 * s.size);
    box.SetAsBox(half, half);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.density = static_cast<float>(s.density);
    fd.friction = static_cast<float>(s.friction);
    addDynamic(body->CreateFixture(&fd));

    // Top-down floor friction: a friction joint to the static ground body whose force limit
    // is the Coulomb force mu*m*g. The torque limit mu*m*g*0.383*size is the friction torque
    // of a uniformly loaded square spinning about its centre (mean distance 0.383*side).
    Block b;
    b.body = body;
    b.kind = def.kind;
    const double weight = body->GetMass() * env.physics.gravity;
    b.max_force = static_cast<float>(s.ground_friction * weight);
    b.max_torque = static_cast<float>(s.ground_friction * weight * 0.383 * s.size);
    b2FrictionJointDef fj;
    fj.Initialize(ground, body, body->GetWorldCenter());
    fj.maxForce = b.max_force;
    fj.maxTorque = b.max_torque;
    b.friction = static_cast<b2FrictionJoint*>(world.CreateJoint(&fj));
    blocks.push_back(b);
    bodies.push_back(body);
  }
};

World::World(const EnvironmentDef& env) : impl_(std::make_unique<Impl>(env)) {
  Impl& m = *impl_;
  b2BodyDef gd;
  gd.type = b2_staticBody;
  m.ground = m.world.CreateBody(&gd);  // no fixtures: never hit, not in the hash

  const double w = env.arena_width;
  const double h = env.arena_height;
  const double t = env.wall_thickness;
  m.addWall(0, {0.5 * w, -0.5 * t}, {0.5 * w + t, 0.5 * t});
  m.addWall(1, {0.5 * w, h + 0.5 * t}, {0.5 * w + t, 0.5 * t});
  m.addWall(2, {-0.5 * t, 0.5 * h}, {0.5 * t, 0.5 * h});
  m.addWall(3, {w + 0.5 * t, 0.5 * h}, {0.5 * t, 0.5 * h});
  std::uint32_t wall = 4;
  for (const Rect& box : env.obstacles) {
    m.addWall(wall++, (box.min + box.max) * 0.5, (box.max - box.min) * 0.5);
  }
  for (const BlockDef& b : env.blocks) {
    m.addBlock(b);
  }
  m.grid.configure(w, h, t, env.blocks.size());
  m.grid.rebuild(m.dynamic_fixtures, m.dynamic_extents);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const EnvironmentDef& World::environment() const {
  return impl_->env;
}

RobotId World::addRobot(Vec2 position, double heading) {
  Impl& m = *impl_;
  ++m.version;
  const auto index = static_cast<std::uint32_t>(m.robots.size());
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = toB2(position);
  bd.fixedRotation = true;
  bd.userData.pointer = encode(HitKind::Robot, index);
  b2Body* body = m.world.CreateBody(&bd);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(m.env.robots.radius);
  b2FixtureDef fd;
  fd.shape = &disc;
  fd.density = static_cast<float>(m.env.robots.density);
  fd.friction = static_cast<float>(m.env.robots.friction);
  m.addDynamic(body->CreateFixture(&fd));
  Impl::Robot r;
  r.body = body;
  r.heading = heading;
  m.robots.push_back(r);
  m.bodies.push_back(body);
  return RobotId{index};
}

void World::step() {
  Impl& m = *impl_;
  ++m.version;
  const PhysicsSettings& p = m.env.physics;
  const auto dt = static_cast<float>(p.turn_seconds / p.steps_per_turn);
  for (int s = 0; s < p.steps_per_turn; ++s) {
    for (Impl::Robot& r : m.robots) {
      const Vec2 v = r.failed ? Vec2{} : r.command;
      r.body->SetLinearVelocity(toB2(v));
    }
    m.world.Step(dt, p.velocity_iterations, p.position_iterations);
  }
  ++m.turn;
  if (m.grid_robots != m.robots.size()) {
    // Robots were added: resize the grid for them.
    m.grid.configure(m.env.arena_width, m.env.arena_height, m.env.wall_thickness,
                     m.dynamic_fixtures.size());
    m.grid_robots = m.robots.size();
  }
  m.grid.rebuild(m.dynamic_fixtures, m.dynamic_extents);
}

std::uint64_t World::version() const {
  return impl_->version;
}

base::Turn World::turn() const {
  return impl_->turn;
}

std::size_t World::robotCount() const {
  return impl_->robots.size();
}

std::vector<RobotId> World::robots() const {
  std::vector<RobotId> out;
  for (std::uint32_t i = 0; i < impl_->robots.size(); ++i) {
    out.push_back(RobotId{i});
  }
  return out;
}

void World::commandVelocity(RobotId robot, Vec2 velocity) {
  Impl::Robot& r = impl_->robot(robot);
  if (r.failed) {
    return;
  }
  if (!std::isfinite(velocity.x)) {
    velocity.x = 0.0;
  }
  if (!std::isfinite(velocity.y)) {
    velocity.y = 0.0;
  }
  const double speed = length(velocity);
  const double max_speed = impl_->env.robots.max_speed;
  if (speed > max_speed) {
    velocity = velocity * (max_speed / speed);
  }
  r.command = velocity;
  if (speed > 1e-9) {
    r.heading = std::atan2(velocity.y, velocity.x);
  }
}

Vec2 World::commandedVelocity(RobotId robot) const {
  return impl_->robot(robot).command;
}
Vec2 World::robotPosition(RobotId robot) const {
  return fromB2(impl_->robot(robot).body->GetPosition());
}
Vec2 World::robotVelocity(RobotId robot) const {
  return fromB2(impl_->robot(robot).body->GetLinearVelocity());
}
double World::robotHeading(RobotId robot) const {
  return impl_->robot(robot).heading;
}

void World::setFailed(RobotId robot, bool failed) {
  ++impl_->version;
  Impl::Robot& r = impl_->robot(robot);
  if (failed) {
    release(robot);
    r.command = {};
    r.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  }
  r.failed = failed;
}

bool World::failed(RobotId robot) const {
  return impl_->robot(robot).failed;
}

std::size_t World::blockCount() const {
  return impl_->blocks.size();
}

std::vector<BlockId> World::blocks() const {
  std::vector<BlockId> out;
  for (std::uint32_t i = 0; i < impl_->blocks.size(); ++i) {
    out.push_back(BlockId{i});
  }
  return out;
}

ObjectKind World::objectKind(BlockId block) const {
  return impl_->block(block).kind;
}
Vec2 World::blockPosition(BlockId block) const {
  return fromB2(impl_->block(block).body->GetPosition());
}
double World::blockAngle(BlockId block) const {
  return impl_->block(block).body->GetAngle();
}
std::optional<RobotId> World::holder(BlockId block) const {
  return impl_->block(block).holder;
}
bool World::identified(BlockId block) const {
  return impl_->block(block).identified;
}
void World::markIdentified(BlockId block) {
  impl_->block(block).identified = true;
}

std::optional<BlockId> World::blockAt(Vec2 p, double tolerance) const {
  std::optional<BlockId> best;
  double best_distance = tolerance;
  const Impl& m = *impl_;
  if (m.grid.valid()) {
    // The blocks near p from the grid; the same choice as the walk below: the nearest within
    // the tolerance, of equally near ones the highest id.
    m.grid.query(p.x - tolerance, p.y - tolerance, p.x + tolerance, p.y + tolerance,
                 [&](const BodyGrid::Entry& e) {
                   const std::uintptr_t tag = e.fixture->GetBody()->GetUserData().pointer;
                   if (kindOf(tag) != HitKind::Block) {
                     return;
                   }
                   const std::uint32_t i = indexOf(tag);
                   const double d = dist(p, blockPosition(BlockId{i}));
                   if (d < best_distance || (d == best_distance && (!best || i > best->value))) {
                     best = BlockId{i};
                     best_distance = d;
                   }
                 });
    return best;
  }
  for (std::uint32_t i = 0; i < impl_->blocks.size(); ++i) {
    const double d = dist(p, blockPosition(BlockId{i}));
    if (d <= best_distance) {
      best = BlockId{i};
      best_distance = d;
    }
  }
  return best;
}

double World::gap(RobotId robot, BlockId block) const {
  const Square sq{blockPosition(block), impl_->env.block_settings.size, blockAngle(block)};
  return distanceToSquare(robotPosition(robot), sq) - impl_->env.robots.radius;
}

bool World::grab(RobotId robot, BlockId block, double reach) {
  Impl& m = *impl_;
  ++m.version;
  Impl::Robot& r = m.robot(robot);
  Impl::Block& b = m.block(block);
  if (r.failed || r.held || b.holder || gap(robot, block) > reach) {
    return false;
  }
  b2WeldJointDef wd;
  wd.Initialize(r.body, b.body, b.body->GetWorldCenter());
  wd.stiffness = 0.0f;  // rigid
  wd.damping = 0.0f;
  r.weld = m.world.CreateJoint(&wd);
  r.held = block;
  b.holder = robot;
  b.friction->SetMaxForce(0.0f);
  b.friction->SetMaxTorque(0.0f);
  return true;
}

std::optional<BlockId> World::release(RobotId robot) {
  Impl& m = *impl_;
  ++m.version;
  Impl::Robot& r = m.robot(robot);
  if (!r.held) {
    return std::nullopt;
  }
  const BlockId id = *r.held;
  Impl::Block& b = m.block(id);
  m.world.DestroyJoint(r.weld);
  r.weld = nullptr;
  r.held.reset();
  b.holder.reset();
  b.friction->SetMaxForce(b.max_force);
  b.friction->SetMaxTorque(b.max_torque);
  // The prod sets the block down: it keeps its place instead of sliding on.
  b.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  b.body->SetAngularVelocity(0.0f);
  return id;
}

std::optional<BlockId> World::held(RobotId robot) const {
  return impl_->robot(robot).held;
}

RayHit World::castRay(Vec2 from, Vec2 direction, double range,
                      std::optional<RobotId> ignore) const {
  const Impl& m = *impl_;
  const Vec2 to = from + normalized(direction) * range;
  ClosestRay cb;
  if (ignore) {
    const Impl::Robot& r = m.robot(*ignore);
    cb.skip_a = r.body;
    if (r.held) {
      cb.skip_b = m.block(*r.held).body;
    }
  }
  m.world.RayCast(&cb, toB2(from), toB2(to));
  RayHit hit;
  if (cb.fixture == nullptr) {
    hit.distance = range;
    hit.point = to;
    return hit;
  }
  return hitFrom(cb.fixture, cb.point, from);
}

std::size_t World::castRays(RobotId robot, std::span<const Vec2> directions, double start,
                            double range, std::span<RayHit> out) const {
  assert(out.size() >= directions.size());
  const Impl& m = *impl_;
  const Impl::Robot& r = m.robot(robot);
  const Vec2 centre = fromB2(r.body->GetPosition());

  // Every ray lies within `reach` of the centre. The pad covers the rounding to float: a body
  // that any ray touches always overlaps the query box.
  constexpr double kPad = 1e-3;
  double max_d2 = 0.0;
  for (const Vec2 d : directions) {
    max_d2 = std::max(max_d2, dot(d, d));
  }
  const double reach = std::sqrt(max_d2) * std::abs(start) + range + kPad;
  Candidates cand;
  cand.skip_a = r.body;
  cand.skip_b = r.held ? m.block(*r.held).body : nullptr;
  cand.centre_x = centre.x;
  cand.centre_y = centre.y;
  cand.reach = reach;
  if (m.grid.valid()) {
    b2AABB box;
    box.lowerBound = toB2(Vec2{centre.x - reach, centre.y - reach});
    box.upperBound = toB2(Vec2{centre.x + reach, centre.y + reach});
    for (b2Fixture* f : m.static_fixtures) {
      if (b2TestOverlap(f->GetAABB(0), box) && !cand.ReportFixture(f)) {
        break;
      }
    }
    if (!cand.overflow) {
      m.grid.query(centre.x - reach, centre.y - reach, centre.x + reach, centre.y + reach,
                   [&](const BodyGrid::Entry& e) { cand.report(e.fixture, e.x, e.y, e.extent); });
    }
  } else {
    b2AABB box;
    box.lowerBound = toB2(Vec2{centre.x - reach, centre.y - reach});
    box.upperBound = toB2(Vec2{centre.x + reach, centre.y + reach});
    m.world.QueryAABB(&cand, box);
  }

  // A cheaper test first, when every ray starts at the centre (the sonar's ring): a candidate
  // farther than its bound from a ray's line is farther from the ray's segment too, and one
  // behind the centre is as far as the centre is. Its bounds are wider than the exact test's by
  // kPad, so it only skips pairs that the exact test below skips as well: the same fixtures
  // reach Box2D's ray cast, and the hits are the same.
  const bool from_centre = start == 0.0;
  double rel_x[Candidates::kCapacity];
  double rel_y[Candidates::kCapacity];
  double line_bound[Candidates::kCapacity];
  bool far[Candidates::kCapacity];
  if (from_centre) {
    for (int c = 0; c < cand.count; ++c) {
      rel_x[c] = cand.x[c] - centre.x;
      rel_y[c] = cand.y[c] - centre.y;
      line_bound[c] = cand.extent[c] + 2.0 * kPad;  // infinite for unknown extents
      far[c] = rel_x[c] * rel_x[c] + rel_y[c] * rel_y[c] > line_bound[c] * line_bound[c];
    }
  }
  std::size_t hits = 0;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const Vec2 d = directions[i];
    // End points exactly as castRay computes them.
    const Vec2 from = centre + d * start;
    if (cand.overflow) {
      // Crowded: the broad phase's own ray casts are cheaper than testing every candidate.
      out[i] = castRay(from, d, range, robot);
      hits += out[i].kind != HitKind::None ? 1 : 0;
      continue;
    }
    const Vec2 n = normalized(d);
    const Vec2 to = from + n * range;
    RayHit& hit = out[i];
    if (cand.count > 0) {
      b2RayCastInput input;
      input.p1 = toB2(from);
      input.p2 = toB2(to);
      input.maxFraction = 1.0f;
      b2Fixture* best = nullptr;
      float best_fraction = 2.0f;
      const Vec2 seg = to - from;
      const double seg2 = dot(seg, seg);
      for (int c = 0; c < cand.count; ++c) {
        // A shape whose bounding circle (padded for float rounding) misses the segment cannot
        // be hit: skip Box2D's ray cast for it. The hits are the same.
        if (std::isfinite(cand.extent[c])) {
          if (from_centre) {
            const double across = n.x * rel_y[c] - n.y * rel_x[c];
            if (across > line_bound[c] || across < -line_bound[c] ||
                (far[c] && n.x * rel_x[c] + n.y * rel_y[c] < 0.0)) {
              continue;
            }
          }
          const Vec2 rel{cand.x[c] - from.x, cand.y[c] - from.y};
          const double t = seg2 > 0.0 ? std::clamp(dot(rel, seg) / seg2, 0.0, 1.0) : 0.0;
          const Vec2 off = rel - seg * t;
          const double bound = cand.extent[c] + kPad;
          if (dot(off, off) > bound * bound) {
            continue;
          }
        }
        b2RayCastOutput o;
        if (cand.fixtures[c]->RayCast(&o, input, 0) && o.fraction < best_fraction) {
          best = cand.fixtures[c];
          best_fraction = o.fraction;
        }
      }
      if (best != nullptr) {
        // The hit point as b2World::RayCast computes it.
        const b2Vec2 point = (1.0f - best_fraction) * input.p1 + best_fraction * input.p2;
        hit = hitFrom(best, point, from);
        ++hits;
        continue;
      }
    }
    hit.kind = HitKind::None;
    hit.id = 0;
    hit.distance = range;
    hit.point = to;
  }
  return hits;
}

const StructureDef& World::zone(ZoneId zone) const {
  return impl_->env.zone(zone);
}

std::optional<BlockId> World::cellOccupant(ZoneId zone, int cell) const {
  const StructureDef& s = this->zone(zone);
  if (cell < 0 || cell >= s.cell_count) {
    return std::nullopt;
  }
  for (std::uint32_t i = 0; i < impl_->blocks.size(); ++i) {
    const Impl::Block& b = impl_->blocks[i];
    if (!b.holder && s.cellOf(fromB2(b.body->GetPosition())) == cell) {
      return BlockId{i};
    }
  }
  return std::nullopt;
}

std::vector<std::optional<BlockId>> World::occupancy(ZoneId zone) const {
  const StructureDef& s = this->zone(zone);
  std::vector<std::optional<BlockId>> out(static_cast<std::size_t>(s.cell_count));
  for (std::uint32_t i = 0; i < impl_->blocks.size(); ++i) {
    const Impl::Block& b = impl_->blocks[i];
    if (b.holder) {
      continue;
    }
    const std::optional<int> cell = s.cellOf(fromB2(b.body->GetPosition()));
    if (cell && !out[static_cast<std::size_t>(*cell)]) {
      out[static_cast<std::size_t>(*cell)] = BlockId{i};
    }
  }
  return out;
}

std::uint64_t World::stateHash() const {
  const Impl& m = *impl_;
  base::Fnv1a h;
  for (const b2Body* body : m.bodies) {
    const b2Vec2 p = body->GetPosition();
    const b2Vec2 v = body->GetLinearVelocity();
    h.f32(p.x);
    h.f32(p.y);
    h.f32(body->GetAngle());
    h.f32(v.x);
    h.f32(v.y);
    h.f32(body->GetAngularVelocity());
  }
  for (const Impl::Robot& r : m.robots) {
    h.u64(r.held ? r.held->value : std::numeric_limits<std::uint64_t>::max());
    h.u64(r.failed ? 1 : 0);
  }
  for (const Impl::Block& b : m.blocks) {
    h.u64(b.identified ? 1 : 0);
  }
  h.u64(static_cast<std::uint64_t>(m.turn));
  return h.value();
}

}  // namespace collbing::physics
