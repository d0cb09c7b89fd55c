// Native Pinocchio RNEA, ABA and CRBA timings for the Panda arm (hand and fingers merged into link
// 7), its TCP frame's Jacobian with its time variation (computeJointJacobiansTimeVariation, then
// getFrameJacobian and getFrameJacobianTimeVariation in LOCAL_WORLD_ALIGNED), and constraintDynamics of two Pandas welded to one plate on a free-flyer joint (two 6-D
// rigid constraints, as tests/data/pinocchio_closed_chain.py), for comparison with
// `cargo bench --bench dynamics` and `cdts bench`.
// Build and run: benches/pinocchio_dynamics.sh, which benches/compare.sh calls after installing Pinocchio.
#include <pinocchio/multibody.hpp>
#include <pinocchio/math.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/constrained-dynamics.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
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

// The arm's joints (Panda's URDF placements, joints about z) appended to `model` from `parent`
// at `base`; returns the last joint.
static JointIndex add_arm(Model &model, const SE3 &base, const std::string &prefix) {
  const double h = M_PI / 2;
  const SE3 orig[7] = {X(0, 0, 0.333, 0, 0, 0), X(0, 0, 0, -h, 0, 0), X(0, -0.316, 0, h, 0, 0), X(0.0825, 0, 0, h, 0, 0),
                       X(-0.0825, 0.384, 0, -h, 0, 0), X(0, 0, 0, h, 0, 0), X(0.088, 0, 0, h, 0, 0)};
  const double mass[7] = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 1.495522};
  JointIndex parent = 0;
  for (int i = 0; i < 7; ++i) {
    parent = model.addJoint(parent, JointModelRZ(), i == 0 ? base * orig[i] : orig[i], prefix + std::to_string(i + 1));
    model.appendBodyToJoint(parent, Inertia(mass[i], Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Matrix3d::Identity() * 0.01));
  }
  return parent;
}

// constraintDynamics of two Pandas (bases y = ±0.4 m) welded at their TCPs (0.2104 m beyond
// joint 7, turned -45° about z) to a 1 kg 0.8 x 0.2 x 0.02 m plate; median ns.
static double closed_chain_ns(int n) {
  Model model;
  const JointIndex tip1 = add_arm(model, X(0, 0.4, 0, 0, 0, 0), "a1_joint");
  const JointIndex tip2 = add_arm(model, X(0, -0.4, 0, 0, 0, 0), "a2_joint");
  const JointIndex plate = model.addJoint(0, JointModelFreeFlyer(), SE3::Identity(), "plate");
  const double m = 1.0, a = 0.8, b = 0.2, c = 0.02;
  const Eigen::Vector3d d(b * b + c * c, a * a + c * c, a * a + b * b);
  model.appendBodyToJoint(plate, Inertia(m, Eigen::Vector3d::Zero(), (m / 12.0 * d).asDiagonal()), SE3::Identity());
  const SE3 tcp = X(0, 0, 0.2104, 0, 0, -M_PI / 4);
  PINOCCHIO_STD_VECTOR_WITH_EIGEN_ALLOCATOR(RigidConstraintModel) constraints;
  constraints.push_back(RigidConstraintModel(CONTACT_6D, model, tip1, tcp, plate, X(-0.4, 0, 0, M_PI, 0, 0), LOCAL));
  constraints.push_back(RigidConstraintModel(CONTACT_6D, model, tip2, tcp, plate, X(0.4, 0, 0, M_PI, 0, 0), LOCAL));
  PINOCCHIO_STD_VECTOR_WITH_EIGEN_ALLOCATOR(RigidConstraintData) datas;
  for (const auto &cm : constraints) datas.push_back(RigidConstraintData(cm));
  Data data(model);
  initConstraintDynamics(model, data, constraints, datas);
  ProximalSettings settings(1e-14, 0.0, 1);
  std::vector<Eigen::VectorXd> qs, vs, taus;
  for (int i = 0; i < 64; ++i) {
    qs.push_back(randomConfiguration(model, -Eigen::VectorXd::Ones(model.nq), Eigen::VectorXd::Ones(model.nq)));
    vs.push_back(Eigen::VectorXd::Random(model.nv));
    taus.push_back(Eigen::VectorXd::Random(model.nv));
  }
  volatile double sink = 0;
  double ns = med_ns([&](int i) {
    sink += constraintDynamics(model, data, qs[i & 63], vs[i & 63], taus[i & 63], constraints, datas, settings)[0];
  }, n);
  return ns + 0.0 * sink;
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
  // The TCP (0.2104 m beyond joint 7, turned -45° about z), as the project's panda_hand_tcp.
  const FrameIndex tcp = model.addFrame(Frame("tcp", parent, X(0, 0, 0.2104, 0, 0, -M_PI / 4), OP_FRAME));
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
  Data::Matrix6x J(6, 7), dJ(6, 7);
  J.setZero();
  dJ.setZero();
  double jacobian_rates_ns = med_ns([&](int i) {
    computeJointJacobiansTimeVariation(model, data, qs[i & 63], vs[i & 63]);
    updateFramePlacement(model, data, tcp);
    getFrameJacobian(model, data, tcp, LOCAL_WORLD_ALIGNED, J);
    getFrameJacobianTimeVariation(model, data, tcp, LOCAL_WORLD_ALIGNED, dJ);
    sink += J(0, 0) + dJ(0, 0);
  }, n);
  double closed_ns = closed_chain_ns(n / 10);
  std::printf("{\"rnea_ns\": %.1f, \"aba_ns\": %.1f, \"crba_ns\": %.1f, \"frame_jacobian_time_variation_LWA_ns\": %.1f, "
              "\"constraint_dynamics_ns\": %.1f}\n",
              rnea_ns, aba_ns, crba_ns, jacobian_rates_ns, closed_ns);
  return sink == 12345.678;
}
