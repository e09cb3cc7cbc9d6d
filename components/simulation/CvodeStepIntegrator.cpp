#include "simulation/CvodeStepIntegrator.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <utility>

namespace kneesim::simulation {

namespace {

constexpr std::size_t kMessageSize = 512;
using MessageBuffer = std::array<char, kMessageSize>;

// Fixed buffers, so that recording an error inside a callback cannot allocate or throw.
void store(MessageBuffer& dst, const char* text) {
  std::snprintf(dst.data(), dst.size(), "%s", text ? text : "");
}

bool allFinite(const SimTK::Vector& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", t);
  return buf;
}

std::string flagName(int flag) {
  char* raw = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string name = raw ? raw : "CV_UNKNOWN";
  std::free(raw);
  return name;
}

struct FlagAdvice {
  const char* what;
  const char* fix;
};

FlagAdvice adviceFor(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK:  // the text is composed in fail(), with the numbers
      return {"took maxSteps internal steps without reaching the reporting time",
              "Increase maxSteps or shorten the reporting interval; if steps are tiny, check the model "
              "for chattering or discontinuous forces"};
    case CV_TOO_MUCH_ACC:
      return {"the requested accuracy cannot be met in double precision",
              "Loosen the accuracy (e.g. by a factor 10)"};
    case CV_ERR_FAILURE:
      return {"the local error test failed repeatedly or with |h| = minStep",
              "Loosen the accuracy or reduce minStep; check the model for discontinuous forces near "
              "this time"};
    case CV_CONV_FAILURE:
      return {"the Newton iteration failed to converge repeatedly or with |h| = minStep",
              "Reduce minStep or loosen the accuracy; check the model for singular configurations or "
              "very stiff forces near this time"};
    case CV_LINIT_FAIL:
    case CV_LSETUP_FAIL:
    case CV_LSOLVE_FAIL:
      return {"the dense linear solver failed (singular Newton matrix)",
              "Check the model for a singular mass matrix or configuration near this time"};
    case CV_RHSFUNC_FAIL:
    case CV_UNREC_RHSFUNC_ERR:
      return {"evaluating the model's derivatives failed unrecoverably",
              "Fix the model error reported above"};
    case CV_FIRST_RHSFUNC_ERR:
      return {"evaluating the model's derivatives failed at the initial time",
              "Check the initial state and the model's forces"};
    case CV_REPTD_RHSFUNC_ERR:
      return {"evaluating the model's derivatives failed repeatedly, even with smaller steps",
              "Check the model's forces and controls for NaN or exceptions near this time"};
    default:
      return {"CVODE reported an error", "Check the settings (accuracy, minStep, maxStep) and the model"};
  }
}

}  // namespace

struct CvodeStepIntegrator::Impl {
  Impl(const SimTK::MultibodySystem& sys, const IntegratorSettings& s) : system(sys), settings(s) {
    if (SUNContext_Create(nullptr, &context) != 0 || !context)
      throw std::runtime_error("CVODE: SUNContext_Create failed");
  }
  ~Impl() {
    freeSolver();
    if (savedJacobian) SUNMatDestroy(savedJacobian);
    SUNContext_Free(&context);
  }

  void freeSolver() {
    if (cvode) CVodeFree(&cvode);
    if (linearSolver) SUNLinSolFree(linearSolver);
    if (matrix) SUNMatDestroy(matrix);
    for (N_Vector* v : {&y, &abstol, &weights, &errors}) {
      if (*v) N_VDestroy(*v);
      *v = nullptr;
    }
    linearSolver = nullptr;
    matrix = nullptr;
  }

  void check(int flag, const char* call) const {
    if (flag < 0)
      throw std::runtime_error(std::string("CVODE setup: ") + call + " failed with " + flagName(flag) +
                               (cvodeMessage[0] ? std::string(": ") + cvodeMessage.data() : ""));
  }

  // --- callbacks: C linkage boundary, nothing may escape ---

  static int rhs(realtype t, N_Vector yv, N_Vector ydotv, void* userData) {
    Impl& self = *static_cast<Impl*>(userData);
    ++self.rhsCalls;
    try {
      const realtype* yIn = N_VGetArrayPointer(yv);
      realtype* yDotOut = N_VGetArrayPointer(ydotv);
      SimTK::State& s = self.scratch;
      if (s.getTime() != t) s.updTime() = t;  // unchanged time keeps every realized stage (see setY)
      if (self.setY(s, yIn)) ++self.rhsNewPositions;
      self.realizeDerivatives(s);
      const SimTK::Vector& yDot = s.getYDot();
      for (int i = 0; i < self.ny; ++i) {
        yDotOut[i] = yDot[i];
        if (!std::isfinite(yDot[i])) {
          char text[kMessageSize];
          std::snprintf(text, sizeof text, "%s[%d] is not finite", self.variableName(i),
                        self.variableIndex(i));
          self.noteRhsFailure(t, text);
          return 1;  // recoverable: CVODE retries with a smaller step
        }
      }
      return 0;
    } catch (const std::bad_alloc&) {
      self.noteRhsFailure(t, "out of memory");
      return -1;
    } catch (const std::exception& e) {
      // Simbody throws for e.g. singular configurations, which a smaller step may avoid.
      self.noteRhsFailure(t, e.what());
      return 1;
    } catch (...) {
      self.noteRhsFailure(t, "unknown exception");
      return -1;
    }
  }

  static void errorHandler(int code, const char* module, const char* function, char* msg, void* userData) {
    if (code >= 0 || !userData) return;  // warnings (e.g. t + h == t) are not failures
    Impl& self = *static_cast<Impl*>(userData);
    char text[kMessageSize];
    std::snprintf(text, sizeof text, "%s (in %s)", msg ? msg : "", function ? function : "?");
    store(self.cvodeMessage, text);
  }

  // CVODE's dense difference-quotient Jacobian, computed here (the increments of CVODE's own cvLsDenseDQJac: SUNDIALS'
  // CVODE guide, "Difference-quotient Jacobian approximation": sigma_j = max(sqrt(uround) |y_j|, sigma_0 / w_j),
  // sigma_0 = 1000 |h| uround N ||f||_wrms) so that the last one can be kept across initialize() (the settings'
  // reuseJacobianAcrossRestarts): the first setup of a continued run returns the previous run's, and any later
  // one (CVODE asks again after jacobianReuseSteps steps or a Newton failure) computes a fresh one.
  static int jacobian(realtype t, N_Vector yv, N_Vector fy, SUNMatrix J, void* userData, N_Vector tmp1, N_Vector, N_Vector) {
    Impl& self = *static_cast<Impl*>(userData);
    if (self.offerSavedJacobian) {
      self.offerSavedJacobian = false;
      SUNMatCopy(self.savedJacobian, J);
      ++self.jacobiansReused;
      return 0;
    }
    if (CVodeGetErrWeights(self.cvode, self.weights) < 0) return -1;
    realtype h = 0;
    CVodeGetCurrentStep(self.cvode, &h);
    const realtype uround = std::numeric_limits<realtype>::epsilon();
    const realtype srur = std::sqrt(uround);
    const realtype fnorm = N_VWrmsNorm(fy, self.weights);
    const realtype minInc = fnorm != 0 ? 1000 * std::abs(h) * uround * self.ny * fnorm : 1.0;
    realtype* y = N_VGetArrayPointer(yv);
    const realtype* w = N_VGetArrayPointer(self.weights);
    const realtype* f0 = N_VGetArrayPointer(fy);
    const realtype* f1 = N_VGetArrayPointer(tmp1);
    for (int j = 0; j < self.ny; ++j) {
      const realtype saved = y[j];
      const realtype inc = std::max(srur * std::abs(saved), minInc / w[j]);
      y[j] += inc;
      const int flag = rhs(t, yv, tmp1, userData);
      ++self.rhsForJacobians;
      y[j] = saved;
      if (flag != 0) return flag;
      realtype* column = SUNDenseMatrix_Column(J, j);
      for (int i = 0; i < self.ny; ++i) column[i] = (f1[i] - f0[i]) / inc;
    }
    ++self.jacobiansComputed;
    if (self.settings.reuseJacobianAcrossRestarts) {
      if (!self.savedJacobian) self.savedJacobian = SUNDenseMatrix(self.ny, self.ny, self.context);
      if (!self.savedJacobian) return -1;
      SUNMatCopy(J, self.savedJacobian);
    }
    return 0;
  }

  // --- helpers ---

  // Writes only the parts of y that differ from the state's: an unchanged q keeps the Position-stage caches
  // (paths, wrapping, contact geometry) valid. CVODE's finite-difference Jacobian perturbs one variable per
  // evaluation, so for every speed and auxiliary-state column the positions are not evaluated again.
  // Returns whether q changed.
  bool setY(SimTK::State& s, const realtype* values) const {
    auto differs = [](const SimTK::Vector& v, const realtype* x, int n) {
      for (int i = 0; i < n; ++i)
        if (v[i] != x[i]) return true;
      return false;
    };
    const bool newQ = differs(s.getQ(), values, nq);
    if (newQ) {
      SimTK::Vector& q = s.updQ();
      for (int i = 0; i < nq; ++i) q[i] = values[i];
    }
    if (differs(s.getU(), values + nq, nu)) {
      SimTK::Vector& u = s.updU();
      for (int i = 0; i < nu; ++i) u[i] = values[nq + i];
    }
    if (differs(s.getZ(), values + nq + nu, nz)) {
      SimTK::Vector& z = s.updZ();
      for (int i = 0; i < nz; ++i) z[i] = values[nq + nu + i];
    }
    return newQ;
  }

  // Prescribed motion is part of the model: apply it before each evaluation,
  // exactly as Simbody's own integrators do.
  void realizeDerivatives(SimTK::State& s) const {
    system.realize(s, SimTK::Stage::Time);
    system.prescribeQ(s);
    system.realize(s, SimTK::Stage::Position);
    system.prescribeU(s);
    system.realize(s, SimTK::Stage::Acceleration);
  }

  const char* variableName(int i) const { return i < nq ? "qdot" : i < nq + nu ? "udot" : "zdot"; }
  int variableIndex(int i) const { return i < nq ? i : i < nq + nu ? i - nq : i - nq - nu; }

  void noteRhsFailure(double t, const char* text) noexcept {
    if (rhsFailed) return;  // the first failure in a stepTo() is the informative one
    rhsFailed = true;
    rhsFailureTime = t;
    store(rhsMessage, text);
  }

  // Bring `s` (time and y already set) onto the constraint manifold, or just
  // apply prescribed motion, and realize it for reporting.
  void finishReportedState(SimTK::State& s) const {
    if (settings.projectConstraints)
      system.project(s, settings.constraintTolerance);  // also applies prescribed motion
    else
      system.prescribe(s);
    system.realize(s, SimTK::Stage::Acceleration);
  }

  // Weighted RMS (CVODE's own error weights) of reported y minus CVODE's y.
  double correctionNorm(const SimTK::State& s) {
    if (CVodeGetErrWeights(cvode, weights) < 0) return INFINITY;
    const realtype* w = N_VGetArrayPointer(weights);
    const realtype* yc = N_VGetArrayPointer(y);
    const SimTK::Vector& yr = s.getY();
    double sum = 0;
    for (int i = 0; i < ny; ++i) {
      const double d = (yr[i] - yc[i]) * w[i];
      sum += d * d;
    }
    return std::sqrt(sum / ny);
  }

  // CVODE's own counters since the last (re)initialization.
  CvodeStatistics cvodeCounters() const {
    CvodeStatistics c;
    if (!cvode) return c;
    CVodeGetNumSteps(cvode, &c.steps);
    CVodeGetNumJacEvals(cvode, &c.jacobianEvaluations);
    CVodeGetNumLinRhsEvals(cvode, &c.rhsForJacobians);
    CVodeGetNumLinSolvSetups(cvode, &c.linearSetups);
    CVodeGetNumNonlinSolvIters(cvode, &c.newtonIterations);
    CVodeGetNumNonlinSolvConvFails(cvode, &c.newtonFailures);
    CVodeGetNumErrTestFails(cvode, &c.errorTestFailures);
    if (settings.stabilityLimitDetection) CVodeGetNumStabLimOrderReds(cvode, &c.stabilityOrderReductions);
    CVodeGetLastOrder(cvode, &c.lastOrder);
    CVodeGetLastStep(cvode, &c.lastStep);
    return c;
  }

  // Counts the variable with the largest weighted local error estimate of the last step (statistics()).
  void noteLargestError() {
    if (CVodeGetEstLocalErrors(cvode, errors) < 0 || CVodeGetErrWeights(cvode, weights) < 0) return;
    const realtype* e = N_VGetArrayPointer(errors);
    const realtype* w = N_VGetArrayPointer(weights);
    int largest = 0;
    for (int i = 1; i < ny; ++i)
      if (std::abs(e[i] * w[i]) > std::abs(e[largest] * w[largest])) largest = i;
    if (static_cast<int>(largestErrorCounts.size()) != ny) largestErrorCounts.assign(ny, 0);
    ++largestErrorCounts[largest];
  }

  void restartFrom(const SimTK::State& s) {
    const CvodeStatistics c = cvodeCounters();  // CVodeReInit zeroes CVODE's counters
    stepsBeforeRestart += c.steps;
    countersBeforeRestart.addSolverCounters(c);
    realtype* yc = N_VGetArrayPointer(y);
    const SimTK::Vector& yr = s.getY();
    for (int i = 0; i < ny; ++i) yc[i] = yr[i];
    check(CVodeReInit(cvode, s.getTime(), y), "CVodeReInit");
    ++restarts;
  }

  // Keep the last good state CVODE reached (y at tReached) if it is finite and
  // can be realized; otherwise the previous report stays.
  void keepLastGoodState(double tReached) {
    if (!(tReached > reported.getTime())) return;
    const realtype* yc = N_VGetArrayPointer(y);
    for (int i = 0; i < ny; ++i)
      if (!std::isfinite(yc[i])) return;
    try {
      SimTK::State s = reported;
      s.updTime() = tReached;
      setY(s, yc);
      finishReportedState(s);
      if (allFinite(s.getYDot())) reported = std::move(s);  // a copy would drop the realization
    } catch (...) {
    }
  }

  [[noreturn]] void fail(int flag, double tReached, double tOut) {
    failed = true;
    keepLastGoodState(tReached);
    const FlagAdvice advice = adviceFor(flag);
    std::string reason = advice.what;
    if (flag == CV_TOO_MUCH_WORK)
      reason = "took maxSteps = " + std::to_string(settings.maxSteps) +
               " internal steps without reaching t = " + seconds(tOut) + " s";
    reason += " (" + flagName(flag) + ")";
    if (rhsFailed) reason += "; model evaluation at t = " + seconds(rhsFailureTime) + " s: " + rhsMessage.data();
    if (cvodeMessage[0]) reason += "; CVODE: " + std::string(cvodeMessage.data());
    throw IntegrationFailure("CVODE", std::max(tReached, reported.getTime()), reason, advice.fix);
  }

  const SimTK::MultibodySystem& system;
  IntegratorSettings settings;
  SUNContext context = nullptr;
  void* cvode = nullptr;
  N_Vector y = nullptr;        // CVODE's solution vector, [q; u; z]
  N_Vector abstol = nullptr;
  N_Vector weights = nullptr;  // scratch for CVodeGetErrWeights
  N_Vector errors = nullptr;   // scratch for CVodeGetEstLocalErrors
  std::vector<long> largestErrorCounts;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linearSolver = nullptr;
  SUNMatrix savedJacobian = nullptr;  // the last Jacobian computed (reuseJacobianAcrossRestarts)
  double lastReportedTime = NAN;      // of the previous run: initialize() at this time continues it
  bool offerSavedJacobian = false;    // the next Jacobian request may take savedJacobian
  long jacobiansComputed = 0, jacobiansReused = 0, rhsForJacobians = 0;  // since initialize()

  SimTK::State scratch;   // written by every right-hand-side call
  SimTK::State reported;   // last reported (or last good) state
  SimTK::State candidate;  // the next report is built here, then swapped with `reported`
  int nq = 0, nu = 0, nz = 0, ny = 0;
  bool initialized = false;
  bool failed = false;

  long rhsCalls = 0;
  long rhsNewPositions = 0;  // right-hand sides whose q differed from the previous one's
  long stepsBeforeRestart = 0;
  CvodeStatistics countersBeforeRestart;
  long restarts = 0;

  bool rhsFailed = false;
  double rhsFailureTime = 0;
  MessageBuffer rhsMessage{};
  MessageBuffer cvodeMessage{};
};

CvodeStepIntegrator::CvodeStepIntegrator(const SimTK::MultibodySystem& system,
                                         const IntegratorSettings& settings) {
  validate(settings);
  impl_ = std::make_unique<Impl>(system, settings);
}

CvodeStepIntegrator::~CvodeStepIntegrator() = default;

void CvodeStepIntegrator::initialize(const SimTK::State& s0) {
  Impl& m = *impl_;
  m.freeSolver();
  m.initialized = m.failed = m.rhsFailed = false;
  // A continuation (the new initial time is the last one reported, as CMC's windows follow each other) may start from
  // the previous run's last Jacobian; the state there differs by one step's worth at most.
  m.offerSavedJacobian = m.settings.reuseJacobianAcrossRestarts && m.savedJacobian && s0.getTime() == m.lastReportedTime &&
                         SUNDenseMatrix_Rows(m.savedJacobian) == s0.getNY();
  m.rhsCalls = m.rhsNewPositions = m.stepsBeforeRestart = m.restarts = 0;
  m.jacobiansComputed = m.jacobiansReused = m.rhsForJacobians = 0;
  m.countersBeforeRestart = {};
  m.largestErrorCounts.clear();
  m.cvodeMessage[0] = m.rhsMessage[0] = '\0';

  m.reported = s0;
  try {
    if (m.reported.getSystemStage() < SimTK::Stage::Model) m.system.realizeModel(m.reported);
    m.finishReportedState(m.reported);
  } catch (const std::exception& e) {
    throw IntegrationFailure("CVODE", s0.getTime(),
                             std::string("the initial state could not be realized or projected: ") + e.what(),
                             "Assemble the model (satisfy its constraints) before simulating and check the "
                             "initial coordinates and speeds");
  }
  if (!allFinite(m.reported.getY()) || !allFinite(m.reported.getYDot()))
    throw IntegrationFailure("CVODE", s0.getTime(), "the initial state or its derivatives are not finite",
                             "Check the initial coordinates, speeds and the model's forces");

  m.scratch = m.reported;  // allocated once here, reused by every right-hand side
  m.scratch.invalidateAll(SimTK::Stage::Time);  // its copied caches may hold forces of controls since changed
  m.candidate = m.reported;
  m.nq = m.reported.getNQ();
  m.nu = m.reported.getNU();
  m.nz = m.reported.getNZ();
  m.ny = m.reported.getNY();
  if (m.ny == 0) {  // nothing to integrate; stepTo() only advances time
    m.initialized = true;
    return;
  }

  m.y = N_VNew_Serial(m.ny, m.context);
  m.abstol = N_VNew_Serial(m.ny, m.context);
  m.weights = N_VNew_Serial(m.ny, m.context);
  m.errors = N_VNew_Serial(m.ny, m.context);
  if (!m.y || !m.abstol || !m.weights || !m.errors) throw std::runtime_error("CVODE: N_VNew_Serial failed");

  realtype* y = N_VGetArrayPointer(m.y);
  realtype* atol = N_VGetArrayPointer(m.abstol);
  const SimTK::Vector& y0 = m.reported.getY();
  const SimTK::Vector& uWeights = m.reported.getUWeights();
  const SimTK::Vector& zWeights = m.reported.getZWeights();
  auto unit = [](double weight) { return weight > 0 && std::isfinite(weight) ? 1 / weight : 1.0; };
  const double acc = m.settings.accuracy;
  for (int i = 0; i < m.ny; ++i) {
    y[i] = y0[i];
    if (i < m.nq)
      atol[i] = acc;  // Simbody measures q in units of 1 (radian or length unit)
    else if (i < m.nq + m.nu)
      atol[i] = acc * unit(uWeights[i - m.nq]);
    else
      atol[i] = acc * unit(zWeights[i - m.nq - m.nu]);
  }

  m.cvode = CVodeCreate(CV_BDF, m.context);
  if (!m.cvode) throw std::runtime_error("CVODE: CVodeCreate failed");
  // Installed first so that even setup errors land in our message, not on stderr.
  m.check(CVodeSetErrHandlerFn(m.cvode, &Impl::errorHandler, &m), "CVodeSetErrHandlerFn");
  m.check(CVodeInit(m.cvode, &Impl::rhs, m.reported.getTime(), m.y), "CVodeInit");
  m.check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
  m.check(CVodeSVtolerances(m.cvode, acc, m.abstol), "CVodeSVtolerances");

  m.matrix = SUNDenseMatrix(m.ny, m.ny, m.context);
  m.linearSolver = m.matrix ? SUNLinSol_Dense(m.y, m.matrix, m.context) : nullptr;
  if (!m.matrix || !m.linearSolver) throw std::runtime_error("CVODE: dense linear solver creation failed");
  m.check(CVodeSetLinearSolver(m.cvode, m.linearSolver, m.matrix), "CVodeSetLinearSolver");
  // The difference-quotient Jacobian (ny extra right-hand sides per setup), CVODE's own or ours (jacobian()).
  if (m.settings.reuseJacobianAcrossRestarts) m.check(CVodeSetJacFn(m.cvode, &Impl::jacobian), "CVodeSetJacFn");

  if (m.settings.jacobianReuseSteps > 0)
    m.check(CVodeSetJacEvalFrequency(m.cvode, m.settings.jacobianReuseSteps), "CVodeSetJacEvalFrequency");
  if (m.settings.maxOrder > 0) m.check(CVodeSetMaxOrd(m.cvode, m.settings.maxOrder), "CVodeSetMaxOrd");
  if (m.settings.stabilityLimitDetection) m.check(CVodeSetStabLimDet(m.cvode, SUNTRUE), "CVodeSetStabLimDet");
  m.check(CVodeSetMaxNumSteps(m.cvode, m.settings.maxSteps), "CVodeSetMaxNumSteps");
  if (m.settings.minStep > 0) m.check(CVodeSetMinStep(m.cvode, m.settings.minStep), "CVodeSetMinStep");
  if (m.settings.maxStep > 0) m.check(CVodeSetMaxStep(m.cvode, m.settings.maxStep), "CVodeSetMaxStep");
  m.initialized = true;
}

void CvodeStepIntegrator::stepTo(double tFinal) {
  Impl& m = *impl_;
  if (!m.initialized) throw std::logic_error("CVODE: stepTo() called before initialize()");
  if (m.failed) throw std::logic_error("CVODE: stepTo() after a failure; call initialize() again");
  const double tNow = m.reported.getTime();
  if (!std::isfinite(tFinal) || tFinal < tNow)
    throw std::invalid_argument("CVODE: stepTo(" + seconds(tFinal) + ") is before the current time " +
                                seconds(tNow));
  if (tFinal == tNow) return;

  if (m.ny == 0) {
    m.reported.updTime() = tFinal;
    m.system.realize(m.reported, SimTK::Stage::Acceleration);
    return;
  }

  m.rhsFailed = false;
  m.cvodeMessage[0] = m.rhsMessage[0] = '\0';
  // Controls (a ControlSource outside the State) may have changed since the last call: nothing the right-hand
  // side kept realized (setY's reuse) may carry over into this interval.
  m.scratch.invalidateAll(SimTK::Stage::Time);
  realtype tReached = tNow;
  const int flag = CVode(m.cvode, tFinal, m.y, &tReached, CV_NORMAL);
  if (flag < 0) m.fail(flag, tReached, tFinal);

  // y now holds CVODE's (interpolated) solution at exactly tFinal. Build the
  // report in the spare state so that a failure here leaves the last good one.
  SimTK::State& s = m.candidate;
  s.updTime() = tFinal;
  m.setY(s, N_VGetArrayPointer(m.y));
  try {
    m.finishReportedState(s);
  } catch (const std::exception& e) {
    m.failed = true;
    throw IntegrationFailure("CVODE", tNow, std::string("constraint projection at t = ") +
                                                seconds(tFinal) + " s failed: " + e.what(),
                             "Tighten the accuracy or shorten the reporting interval so the state drifts "
                             "less between projections, or loosen constraintTolerance");
  }
  if (!allFinite(s.getYDot())) {
    m.failed = true;
    throw IntegrationFailure("CVODE", tNow,
                             "the derivatives of the state reported at t = " + seconds(tFinal) +
                                 " s are not finite",
                             "Check the model's forces and controls for NaN near this time");
  }
  m.noteLargestError();
  if (m.correctionNorm(s) > 1) m.restartFrom(s);
  std::swap(m.reported, m.candidate);
  m.lastReportedTime = tFinal;
}

const SimTK::State& CvodeStepIntegrator::getState() const {
  if (!impl_->initialized) throw std::logic_error("CVODE: getState() called before initialize()");
  return impl_->reported;
}

long CvodeStepIntegrator::stepsTaken() const {
  long nst = 0;
  if (impl_->cvode) CVodeGetNumSteps(impl_->cvode, &nst);
  return impl_->stepsBeforeRestart + nst;
}

long CvodeStepIntegrator::rhsEvaluations() const { return impl_->rhsCalls; }

long CvodeStepIntegrator::reinitializations() const { return impl_->restarts; }

CvodeStatistics CvodeStepIntegrator::statistics() const {
  const Impl& m = *impl_;
  CvodeStatistics c = m.cvodeCounters();
  const CvodeStatistics& b = m.countersBeforeRestart;
  c.steps += m.stepsBeforeRestart;
  c.rhsEvaluations = m.rhsCalls;
  c.rhsWithNewPositions = m.rhsNewPositions;
  c.addSolverCounters(b);
  if (m.settings.reuseJacobianAcrossRestarts) {  // our Jacobian function: CVODE counts its calls, not its right-hand sides
    c.jacobianEvaluations = m.jacobiansComputed;
    c.rhsForJacobians = m.rhsForJacobians;
  }
  c.jacobiansReused = m.jacobiansReused;
  c.largestErrorCounts = m.largestErrorCounts;
  return c;
}

}  // namespace kneesim::simulation
