// The other side of bench/compare.sh: Pinocchio (header-only instantiation, -O3 -march=native),
// a closed-form UR inverse kinematics written here after the classic ur_kinematics algorithm,
// and MuJoCo's RK4 mj_step through its C API.
//
//   reference_bench check DIR    compare with our results (DIR/ours.bin) to 1e-12, print a report
//   reference_bench time DIR     time every operation over the state pool, print `op<TAB>ns`
//
// DIR holds model.txt (the parameter table our Rust side writes; every engine here is built from
// it), states.bin (the shared pool: q, qd, qdd, tau per state, little-endian doubles), ours.bin
// (our results on the first states) and ur10e.mjb (the MuJoCo model built by
// bench/mujoco_model.py from the same model.txt).

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/spatial.hpp>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pin = pinocchio;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Keeps a result alive without changing the code that computes it (as benchmark::DoNotOptimize).
template <class T> static inline void escape(T const &x) { asm volatile("" : : "g"(&x) : "memory"); }

struct Table {
  double d[6], a[6], alpha[6];
  double mass[6], com[6][3], inertia[6][9];
  double gravity[3];
  double h;
};

static Table read_table(const std::string &path) {
  Table t{};
  std::ifstream in(path);
  if (!in) { std::fprintf(stderr, "cannot read %s\n", path.c_str()); std::exit(2); }
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key;
    s >> key;
    int i;
    if (key == "dh") { s >> i >> t.d[i] >> t.a[i] >> t.alpha[i]; }
    else if (key == "link") {
      s >> i >> t.mass[i] >> t.com[i][0] >> t.com[i][1] >> t.com[i][2];
      for (double &x : t.inertia[i]) s >> x;
    } else if (key == "gravity") { s >> t.gravity[0] >> t.gravity[1] >> t.gravity[2]; }
    else if (key == "h") { s >> t.h; }
  }
  return t;
}

// Rx(alpha) with exact zeros and ones for quarter turns (as the Rust table does).
static Eigen::Matrix3d rot_x(double alpha) {
  double s = std::sin(alpha), c = std::cos(alpha);
  if (std::fabs(c) < 1e-15) { c = 0.0; s = s > 0 ? 1.0 : -1.0; }
  if (std::fabs(s) < 1e-15) { s = 0.0; c = c > 0 ? 1.0 : -1.0; }
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

static pin::SE3 dh_fixed(const Table &t, int i) {
  return pin::SE3(rot_x(t.alpha[i]), Eigen::Vector3d(t.a[i], 0.0, t.d[i]));
}

// Joint i turns about z of DH frame i-1; link i is attached to DH frame i = joint frame i * X_i.
static pin::Model build_model(const Table &t, pin::FrameIndex &flange) {
  pin::Model model;
  pin::JointIndex parent = 0;
  pin::SE3 placement = pin::SE3::Identity();
  for (int i = 0; i < 6; ++i) {
    pin::JointIndex j =
        model.addJoint(parent, pin::JointModelRZ(), placement, "joint" + std::to_string(i + 1));
    pin::SE3 X = dh_fixed(t, i);
    Eigen::Matrix3d I;
    for (int k = 0; k < 9; ++k) I(k / 3, k % 3) = t.inertia[i][k];
    pin::Inertia body(t.mass[i], Eigen::Vector3d(t.com[i][0], t.com[i][1], t.com[i][2]), I);
    model.appendBodyToJoint(j, X.act(body), pin::SE3::Identity());
    flange = model.addFrame(pin::Frame("link" + std::to_string(i + 1), j, X, pin::OP_FRAME));
    parent = j;
    placement = X;
  }
  model.gravity = pin::Motion(Eigen::Vector3d(t.gravity[0], t.gravity[1], t.gravity[2]),
                              Eigen::Vector3d::Zero());
  return model;
}

// ------------------------------------------------------------------------------------------
// Closed-form UR inverse kinematics, after the classic ur_kinematics algorithm (ROS-Industrial):
// q1 from the wrist-centre circle, q5 from the flange height over the shoulder plane, q6 from
// the flange axes, then the planar 3R arm (q2, q3, q4). Standard-DH flange pose T (row-major
// 3x4), d1, a2, a3, d4, d5, d6 from the table. Up to 8 solutions in [0, 2 pi).
// ------------------------------------------------------------------------------------------
struct UrLengths { double d1, a2, a3, d4, d5, d6; };

static inline int sgn(double x) { return (x > 0) - (x < 0); }

static int classic_ik(const UrLengths &L, const double T[12], double sols[8][6], double q6_des = 0.0) {
  const double eps = 1e-8, two_pi = 2.0 * M_PI;
  const double T00 = T[0], T01 = T[1], T02 = T[2], T03 = T[3];
  const double T10 = T[4], T11 = T[5], T12 = T[6], T13 = T[7];
  const double T20 = T[8], T21 = T[9], T22 = T[10], T23 = T[11];
  const double d1 = L.d1, a2 = L.a2, a3 = L.a3, d4 = L.d4, d5 = L.d5, d6 = L.d6;
  int n = 0;
  double q1[2];
  {
    const double A = d6 * T12 - T13, B = d6 * T02 - T03, R = A * A + B * B;
    if (std::fabs(A) < eps) {
      double div = std::fabs(std::fabs(d4) - std::fabs(B)) < eps ? -sgn(d4) * sgn(B) : -d4 / B;
      double as = std::asin(div);
      if (std::fabs(as) < eps) as = 0.0;
      q1[0] = as < 0.0 ? as + two_pi : as;
      q1[1] = M_PI - as;
    } else if (std::fabs(B) < eps) {
      double div = std::fabs(std::fabs(d4) - std::fabs(A)) < eps ? sgn(d4) * sgn(A) : d4 / A;
      double ac = std::acos(div);
      q1[0] = ac;
      q1[1] = two_pi - ac;
    } else if (d4 * d4 > R) {
      return 0;
    } else {
      double ac = std::acos(d4 / std::sqrt(R)), at = std::atan2(-B, A);
      double pos = ac + at, neg = -ac + at;
      if (std::fabs(pos) < eps) pos = 0.0;
      if (std::fabs(neg) < eps) neg = 0.0;
      q1[0] = pos >= 0.0 ? pos : two_pi + pos;
      q1[1] = neg >= 0.0 ? neg : two_pi + neg;
    }
  }
  double q5[2][2];
  for (int i = 0; i < 2; ++i) {
    double numer = T03 * std::sin(q1[i]) - T13 * std::cos(q1[i]) - d4;
    double div = std::fabs(std::fabs(numer) - std::fabs(d6)) < eps ? sgn(numer) * sgn(d6) : numer / d6;
    double ac = std::acos(div);
    q5[i][0] = ac;
    q5[i][1] = two_pi - ac;
  }
  for (int i = 0; i < 2; ++i) {
    const double c1 = std::cos(q1[i]), s1 = std::sin(q1[i]);
    for (int j = 0; j < 2; ++j) {
      const double c5 = std::cos(q5[i][j]), s5 = std::sin(q5[i][j]);
      double q6;
      if (std::fabs(s5) < eps) {
        q6 = q6_des;
      } else {
        q6 = std::atan2(sgn(s5) * -(T01 * s1 - T11 * c1), sgn(s5) * (T00 * s1 - T10 * c1));
        if (std::fabs(q6) < eps) q6 = 0.0;
        if (q6 < 0.0) q6 += two_pi;
      }
      const double c6 = std::cos(q6), s6 = std::sin(q6);
      const double x04x = -s5 * (T02 * c1 + T12 * s1) - c5 * (s6 * (T01 * c1 + T11 * s1) - c6 * (T00 * c1 + T10 * s1));
      const double x04y = c5 * (T20 * c6 - T21 * s6) - T22 * s5;
      const double p13x = d5 * (s6 * (T00 * c1 + T10 * s1) + c6 * (T01 * c1 + T11 * s1)) - d6 * (T02 * c1 + T12 * s1) +
                          T03 * c1 + T13 * s1;
      const double p13y = T23 - d1 - d6 * T22 + d5 * (T21 * c6 + T20 * s6);
      double c3 = (p13x * p13x + p13y * p13y - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
      if (std::fabs(std::fabs(c3) - 1.0) < eps) c3 = sgn(c3);
      else if (std::fabs(c3) > 1.0) continue;
      const double ac = std::acos(c3);
      const double q3[2] = {ac, two_pi - ac};
      const double denom = a2 * a2 + a3 * a3 + 2 * a2 * a3 * c3, s3 = std::sin(ac);
      const double A = a2 + a3 * c3, B = a3 * s3;
      double q2[2] = {std::atan2((A * p13y - B * p13x) / denom, (A * p13x + B * p13y) / denom),
                      std::atan2((A * p13y + B * p13x) / denom, (A * p13x - B * p13y) / denom)};
      double q4[2];
      for (int k = 0; k < 2; ++k) {
        const double c23 = std::cos(q2[k] + q3[k]), s23 = std::sin(q2[k] + q3[k]);
        q4[k] = std::atan2(c23 * x04y - s23 * x04x, x04x * c23 + x04y * s23);
      }
      for (int k = 0; k < 2; ++k) {
        if (std::fabs(q2[k]) < eps) q2[k] = 0.0; else if (q2[k] < 0.0) q2[k] += two_pi;
        if (std::fabs(q4[k]) < eps) q4[k] = 0.0; else if (q4[k] < 0.0) q4[k] += two_pi;
        double *s = sols[n++];
        s[0] = q1[i]; s[1] = q2[k]; s[2] = q3[k]; s[3] = q4[k]; s[4] = q5[i][j]; s[5] = q6;
      }
    }
  }
  return n;
}

// ------------------------------------------------------------------------------------------
struct State { Vec6 q, qd, qdd, tau; };

static std::vector<double> read_doubles(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) { std::fprintf(stderr, "cannot read %s\n", path.c_str()); std::exit(2); }
  in.seekg(0, std::ios::end);
  size_t n = size_t(in.tellg()) / 8;
  in.seekg(0);
  std::vector<double> v(n);
  in.read(reinterpret_cast<char *>(v.data()), std::streamsize(n * 8));
  return v;
}

static std::vector<State> read_states(const std::string &path) {
  std::vector<double> f = read_doubles(path);
  std::vector<State> s(f.size() / 24);
  for (size_t k = 0; k < s.size(); ++k) {
    const double *p = &f[24 * k];
    for (int i = 0; i < 6; ++i) {
      s[k].q[i] = p[i]; s[k].qd[i] = p[6 + i]; s[k].qdd[i] = p[12 + i]; s[k].tau[i] = p[18 + i];
    }
  }
  return s;
}

struct Engines {
  Table t;
  pin::Model model;
  pin::Data data;
  pin::FrameIndex flange;
  UrLengths L;
  mjModel *mj;
  mjData *md;
  explicit Engines(const std::string &dir)
      : t(read_table(dir + "/model.txt")), model(build_model(t, flange)), data(model) {
    L = {t.d[0], t.a[1], t.a[2], t.d[3], t.d[4], t.d[5]};
    char err[1000] = "";
    mj = mj_loadModel((dir + "/ur10e.mjb").c_str(), nullptr);
    if (!mj) { std::fprintf(stderr, "cannot load %s/ur10e.mjb\n", dir.c_str()); std::exit(2); }
    (void)err;
    mj->opt.timestep = t.h;
    mj->opt.integrator = mjINT_RK4;
    md = mj_makeData(mj);
  }
  ~Engines() { mj_deleteData(md); mj_deleteModel(mj); }

  // Pinocchio's CLIK, as its documented inverse-kinematics example (forward kinematics, SE3 log
  // error in the frame, frame Jacobian through Jlog6, damped least squares, integrate), with a
  // full Newton step (DT = 1) and a tiny damping, from the seed in `q`. Returns the iterations
  // taken (-1 when not converged to `tol`).
  int clik(const pin::SE3 &target, Vec6 &q, double tol = 1e-12, int max_iter = 20) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 6);
    Mat6 Jlog, JJt;
    for (int it = 0; it < max_iter; ++it) {
      pin::forwardKinematics(model, data, q);
      const pin::SE3 fMd = pin::updateFramePlacement(model, data, flange).actInv(target);
      const Vec6 err = pin::log6(fMd).toVector();
      if (err.norm() < tol) return it;
      J.setZero();
      pin::computeFrameJacobian(model, data, q, flange, pin::LOCAL, J);
      pin::Jlog6(fMd.inverse(), Jlog);
      const Mat6 Jm = -Jlog * J;
      JJt.noalias() = Jm * Jm.transpose();
      JJt.diagonal().array() += 1e-12;
      const Vec6 v = -Jm.transpose() * JJt.ldlt().solve(err);
      q = pin::integrate(model, q, v);
    }
    return -1;
  }

  void mj_rk4(const State &s) {
    for (int i = 0; i < 6; ++i) { md->qpos[i] = s.q[i]; md->qvel[i] = s.qd[i]; md->qfrc_applied[i] = s.tau[i]; }
    md->time = 0.0;
    mj_step(mj, md);
  }
};

static void flange_T(const pin::SE3 &M, double T[12]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T[4 * r + c] = M.rotation()(r, c);
    T[4 * r + 3] = M.translation()[r];
  }
}

static double wrap(double x) { return std::remainder(x, 2.0 * M_PI); }

static int check(const std::string &dir) {
  Engines e(dir);
  std::vector<State> pool = read_states(dir + "/states.bin");
  std::vector<double> ours = read_doubles(dir + "/ours.bin");
  const size_t per = 6 * 12 + 36 + 6 + 6 + 36 + 36 + 6 + 12 + 1 + 48 + 5 * 36;
  const size_t n = ours.size() / per;
  double worst[9] = {0};
  const char *names[9] = {"fk (6 link frames)", "fk+jacobian", "rnea", "gravity", "mass matrix",
                          "coriolis matrix", "forward dynamics (as M dqdd)", "rk4 substep (vs MuJoCo)", "-"};
  size_t ik_states = 0, ik_matched = 0, clik_ok = 0, clik_iters = 0;
  // Derivatives: max |ours - reference| / max |reference| per matrix (relative to its scale).
  const char *dnames[5] = {"rnea d tau/d q", "rnea d tau/d qd", "aba d qdd/d q", "aba d qdd/d qd", "aba M^-1"};
  double dworst[5] = {0};
  double ik_worst_pose = 0, clik_worst = 0, fd_forward = 0;
  for (size_t k = 0; k < n; ++k) {
    const State &s = pool[k];
    const double *o = &ours[k * per];
    auto upd = [&](int w, double x) { worst[w] = std::max(worst[w], std::fabs(x)); };
    pin::forwardKinematics(e.model, e.data, s.q);
    for (int j = 1; j <= 6; ++j) {
      pin::SE3 F = e.data.oMi[j] * dh_fixed(e.t, j - 1);
      for (int i = 0; i < 9; ++i) upd(0, F.rotation()(i / 3, i % 3) - o[i]);
      for (int i = 0; i < 3; ++i) upd(0, F.translation()[i] - o[9 + i]);
      o += 12;
    }
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 6);
    J.setZero();
    pin::computeFrameJacobian(e.model, e.data, s.q, e.flange, pin::LOCAL_WORLD_ALIGNED, J);
    for (int i = 0; i < 36; ++i) upd(1, J(i / 6, i % 6) - o[i]);
    o += 36;
    pin::rnea(e.model, e.data, s.q, s.qd, s.qdd);
    for (int i = 0; i < 6; ++i) upd(2, e.data.tau[i] - o[i]);
    o += 6;
    pin::computeGeneralizedGravity(e.model, e.data, s.q);
    for (int i = 0; i < 6; ++i) upd(3, e.data.g[i] - o[i]);
    o += 6;
    pin::crba(e.model, e.data, s.q);
    for (int i = 0; i < 36; ++i) {
      int r = i / 6, c = i % 6;
      upd(4, e.data.M(std::min(r, c), std::max(r, c)) - o[i]);
    }
    o += 36;
    pin::computeCoriolisMatrix(e.model, e.data, s.q, s.qd);
    for (int i = 0; i < 36; ++i) upd(5, e.data.C(i / 6, i % 6) - o[i]);
    o += 36;
    // Forward dynamics: qdd differs by up to cond(M) eps (M's condition number reaches 1e4
    // here), so the difference is compared where it acts, as torque: M (qdd_ours - qdd_aba).
    pin::aba(e.model, e.data, s.q, s.qd, s.tau);
    Vec6 dd;
    for (int i = 0; i < 6; ++i) { dd[i] = o[i] - e.data.ddq[i]; fd_forward = std::max(fd_forward, std::fabs(dd[i])); }
    pin::crba(e.model, e.data, s.q);
    e.data.M.triangularView<Eigen::StrictlyLower>() = e.data.M.transpose();
    const Vec6 dtau = e.data.M * dd;
    for (int i = 0; i < 6; ++i) upd(6, dtau[i]);
    o += 6;
    e.mj_rk4(s);
    for (int i = 0; i < 6; ++i) { upd(7, e.md->qpos[i] - o[i]); upd(7, e.md->qvel[i] - o[6 + i]); }
    o += 12;
    // IK: each of our solutions is one of the classic solver's (mod 2 pi, 1e-9 rad), and the
    // classic solver's solutions reproduce the pose.
    pin::forwardKinematics(e.model, e.data, s.q);
    pin::updateFramePlacements(e.model, e.data);
    const pin::SE3 target = e.data.oMf[e.flange];
    double T[12], sols[8][6];
    flange_T(target, T);
    int nc = classic_ik(e.L, T, sols);
    int count = int(o[0]);
    ++o;
    bool all = true;
    for (int b = 0; b < 8; ++b, o += 6) {
      bool zero = true;
      for (int i = 0; i < 6; ++i) zero = zero && o[i] == 0.0;
      if (zero) continue;
      double best = 1e9;
      for (int c = 0; c < nc; ++c) {
        double d = 0;
        for (int i = 0; i < 6; ++i) d = std::max(d, std::fabs(wrap(sols[c][i] - o[i])));
        best = std::min(best, d);
      }
      all = all && best < 1e-9;
    }
    // Derivatives (our row-major matrices, after the IK block): RNEA's at (q, qd, qdd), ABA's
    // at (q, qd, tau); data.Minv has its upper triangle only.
    pin::computeRNEADerivatives(e.model, e.data, s.q, s.qd, s.qdd);
    const Mat6 rq = e.data.dtau_dq, rv = e.data.dtau_dv;
    pin::computeABADerivatives(e.model, e.data, s.q, s.qd, s.tau);
    Mat6 minv = e.data.Minv;
    minv.triangularView<Eigen::StrictlyLower>() = minv.transpose();
    const Mat6 ref[5] = {rq, rv, e.data.ddq_dq, e.data.ddq_dv, minv};
    for (int m = 0; m < 5; ++m, o += 36) {
      double diff = 0;
      for (int i = 0; i < 36; ++i) diff = std::max(diff, std::fabs(ref[m](i / 6, i % 6) - o[i]));
      dworst[m] = std::max(dworst[m], diff / std::max(ref[m].cwiseAbs().maxCoeff(), 1e-300));
    }
    for (int c = 0; c < nc; ++c) {
      Vec6 qc;
      for (int i = 0; i < 6; ++i) qc[i] = sols[c][i];
      pin::forwardKinematics(e.model, e.data, qc);
      pin::updateFramePlacements(e.model, e.data);
      ik_worst_pose = std::max(ik_worst_pose, pin::log6(target.actInv(e.data.oMf[e.flange])).toVector().norm());
    }
    ++ik_states;
    ik_matched += (all && count == nc) ? 1 : 0;
    // CLIK from a seed up to 0.05 rad away converges back to q.
    Vec6 q = s.q + 0.025 * s.qd;
    int it = e.clik(target, q);
    if (it >= 0) { ++clik_ok; clik_iters += size_t(it); }
    for (int i = 0; i < 6; ++i) clik_worst = std::max(clik_worst, std::fabs(wrap(q[i] - s.q[i])));
  }
  bool ok = true;
  std::printf("cross-check on %zu states (ours - reference, max abs):\n", n);
  for (int w = 0; w < 8; ++w) {
    std::printf("  %-30s %.3e %s\n", names[w], worst[w], worst[w] <= 1e-12 ? "ok" : "FAIL (> 1e-12)");
    ok = ok && worst[w] <= 1e-12;
  }
  std::printf("  %-30s %.3e (cond(M) eps; not a criterion)\n", "forward dynamics (qdd)", fd_forward);
  std::printf("  %-30s %zu of %zu states: the same solutions (count and angles to 1e-9), classic pose residual <= %.1e\n",
              "ik (classic)", ik_matched, ik_states, ik_worst_pose);
  std::printf("  %-30s %zu of %zu converged to 1e-12 (mean %.2f Newton iterations), max |q - q_state| %.1e\n",
              "ik (pinocchio clik)", clik_ok, ik_states, clik_ok ? double(clik_iters) / clik_ok : 0.0, clik_worst);
  ok = ok && ik_matched * 100 >= ik_states * 99 && clik_ok * 100 >= ik_states * 99;
  for (int m = 0; m < 5; ++m) {
    std::printf("  %-30s %.3e relative %s\n", dnames[m], dworst[m], dworst[m] <= 1e-9 ? "ok" : "FAIL (> 1e-9)");
    ok = ok && dworst[m] <= 1e-9;
  }
  return ok ? 0 : 1;
}

template <class F> static double sweep(const std::vector<State> &pool, F &&f) {
  for (const State &s : pool) f(s);
  auto t0 = std::chrono::steady_clock::now();
  for (const State &s : pool) f(s);
  auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(pool.size());
}

static int time_all(const std::string &dir) {
  Engines e(dir);
  std::vector<State> pool = read_states(dir + "/states.bin");
  // IK targets (flange poses) and CLIK seeds, outside the timed loops.
  std::vector<pin::SE3> targets(pool.size());
  std::vector<std::array<double, 12>> Ts(pool.size());
  for (size_t k = 0; k < pool.size(); ++k) {
    pin::forwardKinematics(e.model, e.data, pool[k].q);
    pin::updateFramePlacements(e.model, e.data);
    targets[k] = e.data.oMf[e.flange];
    flange_T(targets[k], Ts[k].data());
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 6);
  size_t k = 0;
  auto idx = [&](const State &s) { return size_t(&s - pool.data()); };
  (void)k;
  std::printf("fk\t%.2f\n", sweep(pool, [&](const State &s) { pin::forwardKinematics(e.model, e.data, s.q); escape(e.data); }));
  std::printf("fk+jacobian\t%.2f\n", sweep(pool, [&](const State &s) {
                J.setZero();
                pin::computeFrameJacobian(e.model, e.data, s.q, e.flange, pin::LOCAL_WORLD_ALIGNED, J);
                escape(J);
              }));
  std::printf("rnea\t%.2f\n", sweep(pool, [&](const State &s) { pin::rnea(e.model, e.data, s.q, s.qd, s.qdd); escape(e.data); }));
  std::printf("gravity\t%.2f\n", sweep(pool, [&](const State &s) { pin::computeGeneralizedGravity(e.model, e.data, s.q); escape(e.data); }));
  std::printf("mass matrix\t%.2f\n", sweep(pool, [&](const State &s) { pin::crba(e.model, e.data, s.q); escape(e.data); }));
  std::printf("coriolis matrix\t%.2f\n", sweep(pool, [&](const State &s) { pin::computeCoriolisMatrix(e.model, e.data, s.q, s.qd); escape(e.data); }));
  std::printf("forward dynamics\t%.2f\n", sweep(pool, [&](const State &s) { pin::aba(e.model, e.data, s.q, s.qd, s.tau); escape(e.data); }));
  std::printf("rnea derivatives\t%.2f\n", sweep(pool, [&](const State &s) {
                pin::computeRNEADerivatives(e.model, e.data, s.q, s.qd, s.qdd);
                escape(e.data);
              }));
  std::printf("aba derivatives\t%.2f\n", sweep(pool, [&](const State &s) {
                pin::computeABADerivatives(e.model, e.data, s.q, s.qd, s.tau);
                escape(e.data);
              }));
  double sols[8][6];
  std::printf("ik (classic)\t%.2f\n", sweep(pool, [&](const State &s) {
                int n = classic_ik(e.L, Ts[idx(s)].data(), sols);
                escape(sols);
                escape(n);
              }));
  std::printf("ik (pinocchio clik)\t%.2f\n", sweep(pool, [&](const State &s) {
                Vec6 q = s.q + 0.025 * s.qd;
                int it = e.clik(targets[idx(s)], q);
                escape(q);
                escape(it);
              }));
  std::printf("rk4 substep (mujoco)\t%.2f\n", sweep(pool, [&](const State &s) { e.mj_rk4(s); escape(*e.md); }));
  return 0;
}

int main(int argc, char **argv) {
  if (argc != 3) { std::fprintf(stderr, "usage: reference_bench check|time DIR\n"); return 2; }
  mju_user_warning = nullptr;
  std::string mode = argv[1], dir = argv[2];
  if (mode == "check") return check(dir);
  if (mode == "time") return time_all(dir);
  std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
  return 2;
}
