// Inverse dynamics of the bundled ADAM model: our RNEA (value; value with its full
// Jacobian w.r.t. q, qd, qdd by forward-mode AD) next to MuJoCo's mj_rne in the same run.
//   build/hzdhlip_bench --benchmark_filter=InverseDynamics
#include <benchmark/benchmark.h>

#include <random>

#include "hzdhlip/dynamics/algorithms.hpp"
#include "hzdhlip/dynamics/autodiff.hpp"
#include "hzdhlip/model/mujoco_model.hpp"

namespace {
using namespace hzdhlip;

struct Fixture {
  MjModelPtr mj = loadMujocoModel(defaultModelPath());
  MjDataPtr d = makeData(mj.get());
  dyn::Model model = dyn::buildModel(mj.get());
  Eigen::VectorXd q, qd, qdd;
  Fixture() {
    std::mt19937 rng(0);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    q = Eigen::VectorXd::NullaryExpr(model.n, [&] { return u(rng); });
    qd = Eigen::VectorXd::NullaryExpr(model.n, [&] { return u(rng); });
    qdd = Eigen::VectorXd::NullaryExpr(model.n, [&] { return u(rng); });
    dyn::toMujoco(model, q, qd, d->qpos, d->qvel);
    for (int i = 0; i < model.n; ++i) d->qacc[i] = qdd[i];
  }
};

void BM_InverseDynamics_Value(benchmark::State& state) {
  Fixture fx;
  dyn::Data<double> data(fx.model);
  Eigen::VectorXd tau(fx.model.n);
  for (auto _ : state) {
    dyn::inverseDynamics(fx.model, data, fx.q, fx.qd, fx.qdd, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_InverseDynamics_Value);

// Value and the n x 3n Jacobian: AD passes over [q; qd] plus dID/dqdd = D(q) from CRBA.
void BM_InverseDynamics_ValueAndJacobian(benchmark::State& state) {
  Fixture fx;
  const int n = fx.model.n;
  dyn::Data<dyn::ADScalar> dad(fx.model);
  dyn::Data<double> data(fx.model);
  Eigen::VectorXd x(2 * n), y;
  x << fx.q, fx.qd;
  Eigen::MatrixXd J, D, Jfull(n, 3 * n);
  auto f = [&](const auto& xx, auto& yy) {
    using S = typename std::decay_t<decltype(xx)>::Scalar;
    yy.resize(n);
    if constexpr (std::is_same_v<S, double>) {
      dyn::inverseDynamics(fx.model, data, xx.head(n), xx.tail(n), fx.qdd, yy);
    } else {
      dyn::inverseDynamics(fx.model, dad, xx.head(n), xx.tail(n), fx.qdd, yy);
    }
  };
  for (auto _ : state) {
    dyn::jacobian(f, x, y, J);
    dyn::massMatrix(fx.model, data, fx.q, D);
    Jfull.leftCols(2 * n) = J;
    Jfull.rightCols(n) = D;
    benchmark::DoNotOptimize(Jfull.data());
  }
}
BENCHMARK(BM_InverseDynamics_ValueAndJacobian);

void BM_InverseDynamics_MujocoRne(benchmark::State& state) {
  Fixture fx;
  mj_forward(fx.mj.get(), fx.d.get());
  for (int i = 0; i < fx.model.n; ++i) fx.d->qacc[i] = fx.qdd[i];
  Eigen::VectorXd tau(fx.model.n);
  for (auto _ : state) {
    mj_rne(fx.mj.get(), fx.d.get(), 1, tau.data());
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_InverseDynamics_MujocoRne);

// mj_rne needs the position and velocity stages first; this is the like-for-like cost.
void BM_InverseDynamics_MujocoKinematicsAndRne(benchmark::State& state) {
  Fixture fx;
  Eigen::VectorXd tau(fx.model.n);
  for (auto _ : state) {
    mj_kinematics(fx.mj.get(), fx.d.get());
    mj_comPos(fx.mj.get(), fx.d.get());
    mj_comVel(fx.mj.get(), fx.d.get());
    mj_rne(fx.mj.get(), fx.d.get(), 1, tau.data());
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_InverseDynamics_MujocoKinematicsAndRne);

void BM_MassMatrix_CRBA(benchmark::State& state) {
  Fixture fx;
  dyn::Data<double> data(fx.model);
  Eigen::MatrixXd D;
  for (auto _ : state) {
    dyn::massMatrix(fx.model, data, fx.q, D);
    benchmark::DoNotOptimize(D.data());
  }
}
BENCHMARK(BM_MassMatrix_CRBA);

}  // namespace
