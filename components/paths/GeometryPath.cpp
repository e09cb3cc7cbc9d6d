#include "paths/GeometryPath.h"

#include "paths/WrapSurfaces.h"
#include "framework/Registry.h"
#include "model/Joint.h"
#include "model/Model.h"

#include <climits>

namespace kneesim::paths {

using SimTK::Vec3;

namespace {

// Path points closer than this [m] are one place: far below any anatomical distance, far above the rounding of a
// pose (about 1e-16 m at a metre).
constexpr double kCoincidentPoints = 1e-12;


// The surface named `name`. Models keep their surfaces in the <WrapObjectSet> of ground and of the bodies, so those
// are searched first, in the order of the tree; only a name not found there costs a walk of the whole tree (frames
// of joints and other components). A walk per PathWrap made loading DM O(wraps x tree): 380 walks of ~10^4 components.
const WrapObject* inSetOf(const PhysicalFrame& frame, const std::string& name) {
  if (!frame.wrapObjects) return nullptr;
  for (const auto& w : frame.wrapObjects.get()->objects)
    if (w->name() == name) return w.get();
  return nullptr;
}

const WrapObject* findWrapObject(const Component& root, const std::string& name) {
  if (const auto* model = dynamic_cast<const Model*>(&root)) {
    if (model->ground)
      if (const WrapObject* w = inSetOf(*model->ground.get(), name)) return w;
    if (model->bodySet)
      for (const auto& body : model->bodySet.get()->objects)
        if (const WrapObject* w = inSetOf(*body, name)) return w;
  }
  for (const WrapObject* w : root.descendantsOfType<WrapObject>())
    if (w->name() == name) return w;
  return nullptr;
}

// The frame a wrap object is fixed to: its <WrapObjectSet>'s owner.
const PhysicalFrame* frameOf(const WrapObject& w) {
  const Component* set = w.parent();
  return set ? dynamic_cast<const PhysicalFrame*>(set->parent()) : nullptr;
}

}  // namespace

void ConditionalPathPoint::validate(DiagnosticList& out) const {
  if (range().size() != 2 || range()[0] > range()[1])
    out.error(locationOf(range), describe() + ": range needs two numbers, min <= max", "give the coordinate's min and max");
}

void MovingPathPoint::validate(DiagnosticList& out) const {
  const struct {
    const ObjectProperty<Function>& f;
    const Socket<Coordinate>& q;
  } axes[3] = {{xLocation, xCoordinate}, {yLocation, yCoordinate}, {zLocation, zCoordinate}};
  for (const auto& a : axes) {
    if (a.f && a.q.path().empty())
      out.error(location(), describe() + ": <" + a.f.name() + "> is given but <" + a.q.xmlTag() + "> is not",
                "name the coordinate the function takes");
    // The generalized force F . dp/dq is applied to the coordinate's speed, which is its rate
    // except for the angles of ball and free joints (angular velocities there).
    const Coordinate* q = a.q.getIfConnected();
    const auto* j = q ? dynamic_cast<const Joint*>(q->parent()) : nullptr;
    if (a.f && j) {
      const std::string joint = j->typeName();
      if (joint == "BallJoint" || (joint == "FreeJoint" && q->indexInJoint() < 3))
        out.error(locationOf(a.q),
                  describe() + ": <" + a.q.xmlTag() + "> is an angle of a " + joint + "; moving path points need coordinates whose speed is their rate",
                  "use a coordinate of a PinJoint, SliderJoint, CustomJoint or a FreeJoint translation");
    }
  }
}

const Choices<WrapMethod>& wrapMethodChoices() {
  static const Choices<WrapMethod> choices{
      {{WrapMethod::Hybrid, "hybrid", {}}, {WrapMethod::Midpoint, "midpoint", {}}, {WrapMethod::Axial, "axial", {}}}};
  return choices;
}

void PathWrap::validate(DiagnosticList& out) const {
  if (range().size() != 2)
    out.error(locationOf(range), describe() + ": range needs two point numbers", "use -1 -1 for the whole path");
  // The surface is looked up by name in the whole model (only possible once the model is read).
  const Component& root = this->root();
  if (!dynamic_cast<const Model*>(&root)) return;
  const WrapObject* w = findWrapObject(root, wrapObject());
  if (!w) {
    std::vector<std::string> names;
    for (const WrapObject* o : root.descendantsOfType<WrapObject>()) names.push_back(o->name());
    const std::string guess = nearestName(wrapObject(), names);
    out.error(locationOf(wrapObject), describe() + ": no WrapObject named '" + wrapObject() + "' in the model",
              guess.empty() ? "name a WrapCylinder, WrapSphere or WrapEllipsoid of one of the bodies"
                            : "did you mean '" + guess + "'?");
    return;
  }
  if (!dynamic_cast<const WrapCylinder*>(w) && !dynamic_cast<const WrapSphere*>(w) &&
      !dynamic_cast<const WrapEllipsoid*>(w))
    out.error(locationOf(wrapObject), describe() + ": paths cannot wrap over a " + w->typeName() + " yet ('" + w->name() + "')",
              "KneeSim wraps over WrapCylinder, WrapSphere and WrapEllipsoid; remove this PathWrap or use one of those");
  if (!frameOf(*w))
    out.error(w->location(), w->describe() + " is not in the wrap_object_set of a body or frame", "move it into a body's <WrapObjectSet>");
}

// ---------------------------------------------------------------------------------------------

struct BuiltPath::Resolved {
  enum class Kind { Fixed, Conditional, Moving };
  struct Axis {
    std::unique_ptr<functions::ScalarFunction> f;  // absent: this coordinate of the point is 0
    CoordinateAddress q;
  };
  struct Point {
    Kind kind = Kind::Fixed;
    SimTK::MobilizedBodyIndex body;
    SimTK::Transform X_BF;  // the point's frame in its body
    Vec3 p_F{0};            // fixed location in that frame
    CoordinateAddress condition;
    double lo = 0, hi = 0;
    std::array<Axis, 3> axes;
  };
  enum class Shape { Cylinder, Sphere, Ellipsoid };
  struct Wrap {
    Shape shape = Shape::Sphere;
    SimTK::MobilizedBodyIndex body;
    SimTK::Transform X_BW;  // the surface frame in its body
    double radius = 0;
    Vec3 semiAxes{0};
    Quadrant quadrant;
    bool active = true;
    int firstSegment = 0, lastSegment = INT_MAX;  // original segments k (points k, k+1) it may act on
  };

  const SimTK::SimbodyMatterSubsystem* matter = nullptr;
  const SimTK::Subsystem* cacheOwner = nullptr;
  SimTK::CacheEntryIndex cache;
  SimTK::CacheEntryIndex speedCache;  // the lengthening speed (Velocity): a muscle's z changes leave it as it is
  std::vector<Point> points;
  std::vector<Wrap> wraps;
  std::size_t capacity = 0;

  const SimTK::MobilizedBody& mobod(SimTK::MobilizedBodyIndex b) const { return matter->getMobilizedBody(b); }
  double q(const SimTK::State& s, const CoordinateAddress& a) const { return mobod(a.mobod).getOneQ(s, a.q); }
  double qdot(const SimTK::State& s, const CoordinateAddress& a) const { return mobod(a.mobod).getOneQDot(s, a.q); }
  // A MovingPathPoint's location in its frame, and optionally its rate of change.
  Vec3 movingLocation(const SimTK::State& s, const Point& p, Vec3* rate = nullptr) const {
    Vec3 p_F(0);
    if (rate) *rate = Vec3(0);
    for (int k = 0; k < 3; ++k) {
      if (!p.axes[k].f) continue;
      const double qk = q(s, p.axes[k].q);
      p_F[k] = p.axes[k].f->valueAt(qk);
      if (rate) (*rate)[k] = p.axes[k].f->derivativeAt(qk, 1) * qdot(s, p.axes[k].q);
    }
    return p_F;
  }
};

GeometryPath::GeometryPath() = default;
GeometryPath::~GeometryPath() = default;
BuiltPath::BuiltPath(std::unique_ptr<Resolved> resolved) : r_(std::move(resolved)) {}
BuiltPath::~BuiltPath() = default;

void GeometryPath::validate(DiagnosticList& out) const {
  const std::size_t n = pathPoints ? pathPoints.get()->objects.size() : 0;
  if (n < 2)
    out.error(location(), describe() + (parent() ? " of " + parent()->describe() : "") + " has " + std::to_string(n) +
                              " path point(s)", "a path needs at least two points in its <PathPointSet>");
  // Two neighbours fixed at one place of one frame: a segment of zero length, which adds nothing to the path and has
  // no direction to pull along (it is skipped when forces are applied). Usually a point copied twice.
  const PathPoint* previous = nullptr;
  if (pathPoints)
    for (const auto& item : pathPoints.get()->objects) {
      const auto* point = dynamic_cast<const PathPoint*>(item.get());
      if (point && previous && !point->parentFrame.path().empty() && point->parentFrame.path() == previous->parentFrame.path() &&
          point->location() == previous->location())
        out.warning(point->locationOf(point->location),
                    "path point '" + point->name() + "' of " + describe() + (parent() ? " of " + parent()->describe() : "") +
                        " is at the same place of the same frame as '" + previous->name() + "' before it: a path segment of zero length",
                    "delete one of the two points, or move it to where the path should run");
      previous = point;
    }
}

std::unique_ptr<BuiltPath> GeometryPath::build(ModelBuildContext& ctx) const {
  using Resolved = BuiltPath::Resolved;
  auto r = std::make_unique<Resolved>();
  r->matter = &ctx.matter;
  r->cacheOwner = &ctx.forces;
  const std::string owner = parent() ? parent()->describe() : describe();
  if (pathPoints)
    for (const auto& item : pathPoints.get()->objects) {
      Resolved::Point p;
      const PhysicalFrame& frame = item->parentFrame.get();
      p.body = ctx.mobilizedBody(frame).getMobilizedBodyIndex();
      p.X_BF = frame.X_BF();
      if (auto* c = dynamic_cast<const ConditionalPathPoint*>(item.get())) {
        p.kind = Resolved::Kind::Conditional;
        p.p_F = toVec3(c->location());
        p.condition = ctx.address(c->coordinate.get());
        p.lo = c->range()[0];
        p.hi = c->range()[1];
      } else if (auto* f = dynamic_cast<const PathPoint*>(item.get())) {
        p.p_F = toVec3(f->location());
      } else if (auto* m = dynamic_cast<const MovingPathPoint*>(item.get())) {
        p.kind = Resolved::Kind::Moving;
        const ObjectProperty<Function>* fs[3] = {&m->xLocation, &m->yLocation, &m->zLocation};
        const Socket<Coordinate>* qs[3] = {&m->xCoordinate, &m->yCoordinate, &m->zCoordinate};
        for (int k = 0; k < 3; ++k) {
          if (!*fs[k]) continue;
          p.axes[k].f = fs[k]->get()->createFunction();
          if (p.axes[k].f->argumentCount() != 1)
            throw InputError(m->location().str() + ": " + m->describe() + ": <" + fs[k]->name() + "> must take one argument");
          p.axes[k].q = ctx.address(qs[k]->get());
        }
      } else {
        throw InputError(item->location().str() + ": " + item->describe() + " is not a path point type KneeSim knows");
      }
      r->points.push_back(std::move(p));
    }
  if (pathWraps)
    for (const auto& pw : pathWraps.get()->objects) {
      const WrapObject* w = findWrapObject(ctx.model, pw->wrapObject());
      const PhysicalFrame* frame = w ? frameOf(*w) : nullptr;
      if (!w || !frame)
        throw InputError(pw->location().str() + ": " + pw->describe() + " of " + owner + ": no usable WrapObject '" +
                         pw->wrapObject() + "'");
      Resolved::Wrap rw;
      if (auto* c = dynamic_cast<const WrapCylinder*>(w)) {
        rw.shape = Resolved::Shape::Cylinder;
        rw.radius = c->radius();
      } else if (auto* s = dynamic_cast<const WrapSphere*>(w)) {
        rw.shape = Resolved::Shape::Sphere;
        rw.radius = s->radius();
      } else if (auto* e = dynamic_cast<const WrapEllipsoid*>(w)) {
        rw.shape = Resolved::Shape::Ellipsoid;
        rw.semiAxes = toVec3(e->dimensions());
      } else {
        throw InputError(pw->location().str() + ": " + pw->describe() + ": cannot wrap over a " + w->typeName());
      }
      rw.body = ctx.mobilizedBody(*frame).getMobilizedBodyIndex();
      rw.X_BW = frame->X_BF() * SimTK::Transform(bodyFixedXYZ(w->xyzBodyRotation()), toVec3(w->translation()));
      rw.quadrant = quadrantOf(w->quadrant());
      rw.active = w->active();
      const auto& range = pw->range();
      if (range.size() == 2) {
        if (range[0] >= 1) rw.firstSegment = static_cast<int>(range[0]) - 1;
        if (range[1] >= 1) rw.lastSegment = static_cast<int>(range[1]) - 2;
      }
      r->wraps.push_back(rw);
    }
  r->capacity = r->points.size() + 2 * r->wraps.size();
  return std::unique_ptr<BuiltPath>(new BuiltPath(std::move(r)));
}

const PathState& GeometryPath::pathAt(const SimTK::State& s) const { return elementOf<BuiltPath>(*this).pathAt(s); }
double GeometryPath::lengtheningSpeed(const SimTK::State& s) const { return elementOf<BuiltPath>(*this).lengtheningSpeed(s); }

void BuiltPath::allocateCache(SimTK::State& state) const {
  PathState empty;
  empty.points.reserve(r_->capacity);
  r_->cache = r_->cacheOwner->allocateLazyCacheEntry(state, SimTK::Stage::Position, new SimTK::Value<PathState>(empty));
  r_->speedCache = r_->cacheOwner->allocateLazyCacheEntry(state, SimTK::Stage::Velocity, new SimTK::Value<double>(SimTK::NaN));
}

const PathState& BuiltPath::pathAt(const SimTK::State& s) const {
  const Resolved& r = *r_;
  if (!r.cacheOwner->isCacheValueRealized(s, r.cache)) {
    PathState& path = SimTK::Value<PathState>::updDowncast(r.cacheOwner->updCacheEntry(s, r.cache)).upd();
    computePath(s, path);
    r.cacheOwner->markCacheValueRealized(s, r.cache);
  }
  return SimTK::Value<PathState>::downcast(r.cacheOwner->getCacheEntry(s, r.cache)).get();
}

void BuiltPath::computePath(const SimTK::State& s, PathState& out) const {
  const Resolved& r = *r_;
  out.points.clear();
  out.points.reserve(r.capacity);  // a no-op unless the state was copied
  out.length = 0;
  out.wrapsApproximate = 0;

  // 1. The points that are in the path now.
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const Resolved::Point& p = r.points[i];
    if (p.kind == Resolved::Kind::Conditional) {
      const double q = r.q(s, p.condition);
      if (q < p.lo || q > p.hi) continue;
    }
    const Vec3 p_F = p.kind == Resolved::Kind::Moving ? r.movingLocation(s, p) : p.p_F;
    PathPointState ps;
    ps.body = p.body;
    ps.p_B = p.X_BF * p_F;
    ps.p_G = r.mobod(p.body).findStationLocationInGround(s, ps.p_B);
    ps.point = static_cast<int>(i);
    ps.segment = static_cast<int>(i);
    out.points.push_back(ps);
  }
  if (out.points.size() < 2) return;

  // 2. Wrapping, one PathWrap at a time, on the straight segment it lengthens most.
  for (const Resolved::Wrap& w : r.wraps) {
    if (!w.active) continue;
    const SimTK::Transform X_GW = r.mobod(w.body).getBodyTransform(s) * w.X_BW;
    int best = -1;
    double bestGain = 0;
    WrapResult bestWrap;
    for (std::size_t j = 0; j + 1 < out.points.size(); ++j) {
      const PathPointState& a = out.points[j];
      if (a.arcToNext >= 0 || a.segment < w.firstSegment || a.segment > w.lastSegment) continue;
      const Vec3 P_W = ~X_GW * a.p_G, S_W = ~X_GW * out.points[j + 1].p_G;
      // Coincident points (a zero-length segment) do not wrap: the straight path between them is already shortest,
      // and the segment has no direction for the wrap geometry.
      if ((S_W - P_W).norm() < kCoincidentPoints) continue;
      WrapResult res;
      switch (w.shape) {
        case Resolved::Shape::Cylinder: res = wrapCylinder(P_W, S_W, w.radius, w.quadrant); break;
        case Resolved::Shape::Sphere: res = wrapSphere(P_W, S_W, w.radius, w.quadrant); break;
        case Resolved::Shape::Ellipsoid: res = wrapEllipsoid(P_W, S_W, w.semiAxes, w.quadrant); break;
      }
      if (!res.wrapped) continue;
      const double gain = res.totalLength(P_W, S_W) - (S_W - P_W).norm();
      if (best < 0 || gain > bestGain) {
        best = static_cast<int>(j);
        bestGain = gain;
        bestWrap = res;
      }
    }
    if (best < 0) continue;
    if (bestWrap.approximate) ++out.wrapsApproximate;
    PathPointState t1, t2;
    t1.body = t2.body = w.body;
    t1.p_B = w.X_BW * bestWrap.T1_W;
    t2.p_B = w.X_BW * bestWrap.T2_W;
    t1.p_G = X_GW * bestWrap.T1_W;
    t2.p_G = X_GW * bestWrap.T2_W;
    t1.segment = t2.segment = out.points[best].segment;
    t1.arcToNext = bestWrap.arcLength;
    out.points.insert(out.points.begin() + best + 1, {t1, t2});
  }

  // 3. Length.
  for (std::size_t j = 0; j + 1 < out.points.size(); ++j) {
    const PathPointState& a = out.points[j];
    out.length += a.arcToNext >= 0 ? a.arcToNext : (out.points[j + 1].p_G - a.p_G).norm();
  }
}

Vec3 BuiltPath::pointVelocity(const SimTK::State& s, const PathPointState& p) const {
  const Resolved& r = *r_;
  const SimTK::MobilizedBody& body = r.mobod(p.body);
  Vec3 v_G = body.findStationVelocityInGround(s, p.p_B);
  if (p.point >= 0 && r.points[p.point].kind == Resolved::Kind::Moving) {
    const Resolved::Point& pt = r.points[p.point];
    Vec3 rate_F;
    r.movingLocation(s, pt, &rate_F);
    v_G += body.getBodyRotation(s) * (pt.X_BF.R() * rate_F);
  }
  return v_G;
}

double BuiltPath::lengtheningSpeed(const SimTK::State& s) const {
  // Cached per state (Velocity), as the path is (Position): computed muscle control integrates a muscle's states at one
  // pose several times (Dormand-Prince's last stage and the next step's first share their time; tools/
  // KneeCMCController.cpp), and each new z asked the speed again.
  const Resolved& r = *r_;
  if (r.cacheOwner->isCacheValueRealized(s, r.speedCache)) return SimTK::Value<double>::downcast(r.cacheOwner->getCacheEntry(s, r.speedCache)).get();
  const PathState& path = pathAt(s);
  double speed = 0;
  Vec3 vPrevious;  // of points[j] when the segment before it was taken: an inner point's velocity is found once
  bool havePrevious = false;
  for (std::size_t j = 0; j + 1 < path.points.size(); ++j) {
    const PathPointState& a = path.points[j];
    const PathPointState& b = path.points[j + 1];
    const Vec3 d = b.p_G - a.p_G;
    const double len = d.norm();
    // Both ends on the wrap surface (the arc moves with it), or coincident points: nothing to add.
    if (a.arcToNext >= 0 || len <= 0) {
      havePrevious = false;
      continue;
    }
    const Vec3 vA = havePrevious ? vPrevious : pointVelocity(s, a);
    vPrevious = pointVelocity(s, b);
    havePrevious = true;
    speed += SimTK::dot(d / len, vPrevious - vA);
  }
  SimTK::Value<double>::updDowncast(r.cacheOwner->updCacheEntry(s, r.speedCache)).upd() = speed;
  r.cacheOwner->markCacheValueRealized(s, r.speedCache);
  return speed;
}

void BuiltPath::applyTension(const SimTK::State& s, double tension, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector& mobilityForces) const {
  const Resolved& r = *r_;
  const PathState& path = pathAt(s);
  // A moving point's location also depends on coordinates: F . dp/dq on each of them.
  auto applyMoving = [&](const PathPointState& p, const Vec3& F_G) {
    if (p.point < 0 || r.points[p.point].kind != Resolved::Kind::Moving) return;
    const Resolved::Point& pt = r.points[p.point];
    const SimTK::Rotation R_GF = r.mobod(p.body).getBodyRotation(s) * pt.X_BF.R();
    const Vec3 F_F = ~R_GF * F_G;
    for (int k = 0; k < 3; ++k) {
      if (!pt.axes[k].f) continue;
      const CoordinateAddress& a = pt.axes[k].q;
      const double dpdq = pt.axes[k].f->derivativeAt(r.q(s, a), 1);
      r.mobod(a.mobod).applyOneMobilityForce(s, a.u, F_F[k] * dpdq, mobilityForces);
    }
  };
  for (std::size_t j = 0; j + 1 < path.points.size(); ++j) {
    const PathPointState& a = path.points[j];
    const PathPointState& b = path.points[j + 1];
    if (a.arcToNext >= 0) continue;
    const Vec3 d = b.p_G - a.p_G;
    const double len = d.norm();
    if (len <= 0) continue;
    const Vec3 F_G = (tension / len) * d;  // on a, towards b
    // As MobilizedBody::applyForceToBodyPoint adds it (whose check of the subsystem costs a dynamic_cast per call).
    bodyForces[a.body] += SimTK::SpatialVec(SimTK::cross(r.mobod(a.body).getBodyRotation(s) * a.p_B, F_G), F_G);
    bodyForces[b.body] += SimTK::SpatialVec(SimTK::cross(r.mobod(b.body).getBodyRotation(s) * b.p_B, -F_G), -F_G);
    applyMoving(a, F_G);
    applyMoving(b, -F_G);
  }
}

}  // namespace kneesim::paths
