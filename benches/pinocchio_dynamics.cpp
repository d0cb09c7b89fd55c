// Native Pinocchio RNEA and ABA timings for the Panda arm with the URDF's link inertias (hand and
// fingers merged into link 7), for comparison with `cargo bench --bench dynamics`.
// Build and run: benches/pinocchio_dynamics.sh, which benches/compare.sh calls after installing Pinocchio.
#include <pinocchio/multibody.hpp>
#include <pinocchio/math.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace pinocchio;
using clk = std::chrono::steady_clock;

template <class F> double med_ns(F &&f, int n, int reps = 25) {
  std::vector<double> v;
  for (int r = 0; r < reps; ++r) {
    auto t0 = clk::now();
    for (int i = 0; i < n; ++i) f(i);
    v.push_back(std::chrono::duration<double, std::nano>(clk::now() - t0).count() / n);
  }
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

static SE3 X(double x, double y, double z, double r, double p, double yw) {
  return SE3(rpy::rpyToMatrix(r, p, yw), Eigen::Vector3d(x, y, z));
}

int main() {
  const double h = M_PI / 2;
  const SE3 orig[7] = {X(0, 0, 0.333, 0, 0, 0), X(0, 0, 0, -h, 0, 0), X(0, -0.316, 0, h, 0, 0), X(0.0825, 0, 0, h, 0, 0),
                       X(-0.0825, 0.384, 0, -h, 0, 0), X(0, 0, 0, h, 0, 0), X(0.088, 0, 0, h, 0, 0)};
  // Masses of the reduced model (link 7 with hand and fingers); the timing does not depend on the values.
  const double mass[7] = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 1.495522};
  Model model;
  JointIndex parent = 0;
  for (int i = 0; i < 7; ++i) {
    parent = model.addJoint(parent, JointModelRZ(), orig[i], "panda_joint" + std::to_string(i + 1));
    model.appendBodyToJoint(parent, Inertia(mass[i], Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Matrix3d::Identity() * 0.01));
  }
  Data data(model);
  std::vector<Eigen::VectorXd> qs, vs, as;
  for (int i = 0; i < 64; ++i) {
    qs.push_back(randomConfiguration(model));
    vs.push_back(Eigen::VectorXd::Random(7));
    as.push_back(Eigen::VectorXd::Random(7));
  }
  volatile double sink = 0;
  const int n = 200000;
  double rnea_ns = med_ns([&](int i) { sink += rnea(model, data, qs[i & 63], vs[i & 63], as[i & 63])[0]; }, n);
  double aba_ns = med_ns([&](int i) { sink += aba(model, data, qs[i & 63], vs[i & 63], as[i & 63])[0]; }, n);
  double crba_ns = med_ns([&](int i) { sink += crba(model, data, qs[i & 63])(0, 0); }, n);
  std::printf("{\"rnea_ns\": %.1f, \"aba_ns\": %.1f, \"crba_ns\": %.1f}\n", rnea_ns, aba_ns, crba_ns);
  return sink == 12345.678;
}
