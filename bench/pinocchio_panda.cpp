// Pinocchio's per-call times through its C++ API, the peer of
// crates/dualarm-spatial/benches/panda.rs (docs/spatial.md#speed). Built and
// run by bench/pinocchio_cpp.sh, which writes the model file this reads
// (the Panda chain from Pinocchio's own URDF parser, through Python, as text:
// per joint its axis, placement and inertia) and the state of the criterion
// bench. Best of 7 repeats of 200000 calls, and the median, in microseconds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea.hpp>

using namespace pinocchio;

template <class F> void time(const char *name, F f) {
  const int calls = 200000;
  std::vector<double> us;
  for (int r = 0; r < 7; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f();
    auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / calls);
  }
  std::sort(us.begin(), us.end());
  std::printf("%-20s %9.3f %10.3f\n", name, us[0], us[3]);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    std::cerr << "usage: pinocchio_panda MODEL.txt\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  int n;
  in >> n;
  Model model;
  JointIndex parent = 0;
  for (int j = 0; j < n; ++j) {
    std::string name;
    double ax, ay, az;
    Eigen::Matrix3d R;
    Eigen::Vector3d p, c;
    double m;
    Eigen::Matrix3d I;
    in >> name >> ax >> ay >> az;
    for (int k = 0; k < 9; ++k) in >> R(k / 3, k % 3);
    for (int k = 0; k < 3; ++k) in >> p(k);
    in >> m;
    for (int k = 0; k < 3; ++k) in >> c(k);
    for (int k = 0; k < 9; ++k) in >> I(k / 3, k % 3);
    SE3 placement(R, p);
    JointIndex id;
    if (ax == 0 && ay == 0 && az == 1)
      id = model.addJoint(parent, JointModelRZ(), placement, name);
    else
      id = model.addJoint(parent, JointModelRevoluteUnaligned(ax, ay, az), placement, name);
    model.appendBodyToJoint(id, Inertia(m, c, I), SE3::Identity());
    parent = id;
  }
  std::string tipname;
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  in >> tipname;
  for (int k = 0; k < 9; ++k) in >> R(k / 3, k % 3);
  for (int k = 0; k < 3; ++k) in >> p(k);
  FrameIndex tip = model.addFrame(Frame(tipname, parent, SE3(R, p), OP_FRAME));
  if (tip >= model.frames.size()) {
    std::cerr << "the tip frame was not added\n";
    return 1;
  }
  Eigen::VectorXd q(n), v(n), a(n);
  for (int k = 0; k < n; ++k) in >> q(k);
  for (int k = 0; k < n; ++k) in >> v(k);
  for (int k = 0; k < n; ++k) in >> a(k);
  Data data(model);
  Eigen::VectorXd tau = rnea(model, data, q, v, a);
  Data::Matrix6x J(6, n);
  J.setZero();
  std::printf("Pinocchio %s through C++, Panda (%d joints)\n", PINOCCHIO_VERSION, n);
  std::printf("%-20s %9s %10s\n", "call", "best us", "median us");
  time("rnea", [&] { rnea(model, data, q, v, a); });
  time("crba", [&] { crba(model, data, q); });
  time("aba", [&] { aba(model, data, q, v, tau); });
  time("frame_jacobian", [&] { computeFrameJacobian(model, data, q, tip, LOCAL_WORLD_ALIGNED, J); });
  time("regressor", [&] { computeJointTorqueRegressor(model, data, q, v, a); });
  time("nonlinear_effects", [&] { nonLinearEffects(model, data, q, v); });
  std::printf("check: tau[1] = %.17g, M(1,1) = %.17g, J(0,0) = %.17g\n", tau[1], data.M(1, 1), J(0, 0));
  return 0;
}
